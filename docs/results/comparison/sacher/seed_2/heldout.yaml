epoch: 400
seed: 1
episodes: 1000
success: 0.973
success_ci95: [0.9610012692469598, 0.9813786172257051]
collision: 0.125
clean_success: 0.855
clean_success_ci95: [0.8318179377037748, 0.875465063771481]
collision_forced: 0.088
clean_success_unforced: 0.9375
