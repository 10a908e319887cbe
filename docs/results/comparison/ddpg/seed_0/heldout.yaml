epoch: 400
seed: 1
episodes: 1000
success: 0.412
success_ci95: [0.3818873112799578, 0.44278619821349985]
collision: 0.155
clean_success: 0.366
clean_success_ci95: [0.3367094419466035, 0.3963161293275252]
collision_forced: 0.088
clean_success_unforced: 0.40131578947368424
