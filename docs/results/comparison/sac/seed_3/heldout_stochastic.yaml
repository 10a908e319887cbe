epoch: 400
seed: 1
episodes: 1000
success: 0.392
success_ci95: [0.3622102251883648, 0.42261635464451514]
collision: 0.124
clean_success: 0.336
clean_success_ci95: [0.30740158982270954, 0.36585358696055253]
collision_forced: 0.088
clean_success_unforced: 0.3684210526315789
