epoch: 400
seed: 20261224
episodes: 5000
success: 0.9722
success_ci95: [0.9672680036457926, 0.9764069786372955]
collision: 0.127
clean_success: 0.851
clean_success_ci95: [0.8408605594417327, 0.8606005137928372]
mean_return: -24.492171206032427
collision_forced: 0.0908
clean_success_unforced: 0.9359876814782226
