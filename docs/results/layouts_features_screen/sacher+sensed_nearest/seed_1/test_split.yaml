epoch: 100
seed: 20261224
episodes: 5000
success: 0.9928
success_ci95: [0.9900487489604066, 0.9947946040025453]
collision: 0.3788
clean_success: 0.6204
clean_success_ci95: [0.6068611825696772, 0.6337539548019528]
mean_return: -54.08900289481215
collision_forced: 0.0872
clean_success_unforced: 0.679666958808063
