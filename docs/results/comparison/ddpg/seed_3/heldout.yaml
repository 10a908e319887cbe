epoch: 400
seed: 1
episodes: 1000
success: 0.407
success_ci95: [0.3769631485524506, 0.4377486285258626]
collision: 0.139
clean_success: 0.368
clean_success_ci95: [0.33866778404766534, 0.3983424801925212]
collision_forced: 0.088
clean_success_unforced: 0.40350877192982454
