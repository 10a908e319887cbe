epoch: 60
seed: 20261224
episodes: 5000
success: 0.6498
success_ci95: [0.6364671523835911, 0.6629028441136698]
collision: 0.344
clean_success: 0.4192
clean_success_ci95: [0.4055902607024418, 0.4329337999318796]
mean_return: -62.93922845291522
collision_forced: 0.0908
clean_success_unforced: 0.4610646722393313
