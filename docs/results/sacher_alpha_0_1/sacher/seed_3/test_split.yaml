epoch: 400
seed: 20261224
episodes: 5000
success: 0.9652
success_ci95: [0.9597522997335795, 0.9699334303767393]
collision: 0.1274
clean_success: 0.8464
clean_success_ci95: [0.8361402010627691, 0.8561279350296954]
mean_return: -24.358322728242296
collision_forced: 0.0908
clean_success_unforced: 0.9309282886053674
