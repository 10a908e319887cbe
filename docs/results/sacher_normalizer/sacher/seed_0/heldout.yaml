epoch: 150
seed: 1
episodes: 1000
success: 0.831
success_ci95: [0.806516311368376, 0.8529503745141864]
collision: 0.232
clean_success: 0.642
clean_success_ci95: [0.6117948042178514, 0.6711183963722509]
collision_forced: 0.088
clean_success_unforced: 0.7039473684210527
