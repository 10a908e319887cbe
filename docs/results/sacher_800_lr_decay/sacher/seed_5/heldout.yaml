epoch: 800
seed: 1
episodes: 1000
success: 0.989
success_ci95: [0.9804106042992137, 0.9938468259019134]
collision: 0.123
clean_success: 0.87
clean_success_ci95: [0.8477319733455312, 0.8894362253751581]
collision_forced: 0.088
clean_success_unforced: 0.9539473684210527
