epoch: 400
seed: 20261224
episodes: 5000
success: 0.9778
success_ci95: [0.9733345120945426, 0.9815318719267608]
collision: 0.133
clean_success: 0.8528
clean_success_ci95: [0.8427085315278058, 0.862349777979762]
mean_return: -24.525997586773826
collision_forced: 0.0908
clean_success_unforced: 0.9379674439067311
