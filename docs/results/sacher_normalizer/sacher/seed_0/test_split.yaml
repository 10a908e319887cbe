epoch: 150
seed: 20261224
episodes: 5000
success: 0.8478
success_ci95: [0.8375764960928126, 0.8574894904342057]
collision: 0.2164
clean_success: 0.6606
clean_success_ci95: [0.6473564996579888, 0.6735969144772589]
mean_return: -39.56541558925782
collision_forced: 0.0908
clean_success_unforced: 0.7265728112626485
