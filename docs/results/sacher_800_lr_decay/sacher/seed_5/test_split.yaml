epoch: 800
seed: 20261224
episodes: 5000
success: 0.9898
success_ci95: [0.9866146950734219, 0.9922332641012003]
collision: 0.1166
clean_success: 0.8766
clean_success_ci95: [0.8671934396735761, 0.885428327221407]
mean_return: -22.04166970410781
collision_forced: 0.0908
clean_success_unforced: 0.964144302683678
