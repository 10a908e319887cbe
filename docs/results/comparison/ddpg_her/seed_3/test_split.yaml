epoch: 400
seed: 20261224
episodes: 5000
success: 0.326
success_ci95: [0.3131451088723858, 0.33912205140449425]
collision: 0.2136
clean_success: 0.277
clean_success_ci95: [0.26477048203688647, 0.28957191303060914]
mean_return: -59.83244057349704
collision_forced: 0.0908
clean_success_unforced: 0.30466344038715354
