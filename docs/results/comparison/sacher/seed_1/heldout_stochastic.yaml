epoch: 400
seed: 1
episodes: 1000
success: 0.956
success_ci95: [0.9414482108495923, 0.9670617854115815]
collision: 0.136
clean_success: 0.831
clean_success_ci95: [0.806516311368376, 0.8529503745141864]
collision_forced: 0.088
clean_success_unforced: 0.9111842105263158
