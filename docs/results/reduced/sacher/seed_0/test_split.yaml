epoch: 60
seed: 20261224
episodes: 5000
success: 0.6862
success_ci95: [0.6731990075598979, 0.698915100235763]
collision: 0.3568
clean_success: 0.4308
clean_success_ci95: [0.41713262715983096, 0.44457362278936513]
mean_return: -63.45470006949587
collision_forced: 0.0908
clean_success_unforced: 0.47382314122305325
