epoch: 60
seed: 20261224
episodes: 5000
success: 0.9832
success_ci95: [0.9792487778494415, 0.9864093149908554]
collision: 0
clean_success: 0.9832
clean_success_ci95: [0.9792487778494415, 0.9864093149908554]
mean_return: -0.6414
