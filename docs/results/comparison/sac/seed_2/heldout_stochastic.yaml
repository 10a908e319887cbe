epoch: 400
seed: 1
episodes: 1000
success: 0.24
success_ci95: [0.21455652518754262, 0.2674333892249461]
collision: 0.123
clean_success: 0.203
clean_success_ci95: [0.17922817876013142, 0.2290449157802884]
collision_forced: 0.088
clean_success_unforced: 0.2225877192982456
