epoch: 60
seed: 1
episodes: 1000
success: 0.103
success_ci95: [0.08565481000508716, 0.1233836362324436]
collision: 0.223
clean_success: 0.075
clean_success_ci95: [0.06025180497346736, 0.0930009397392545]
collision_forced: 0.088
clean_success_unforced: 0.08223684210526316
