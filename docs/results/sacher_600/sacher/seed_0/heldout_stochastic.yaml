epoch: 600
seed: 1
episodes: 1000
success: 0.976
success_ci95: [0.9645370943883885, 0.9838198315333629]
collision: 0.131
clean_success: 0.855
clean_success_ci95: [0.8318179377037748, 0.875465063771481]
collision_forced: 0.088
clean_success_unforced: 0.9375
