epoch: 20
seed: 20261224
episodes: 5000
success: 0
success_ci95: [5.421010862427522e-20, 0.0007677019450571243]
collision: 0
clean_success: 0
clean_success_ci95: [5.421010862427522e-20, 0.0007677019450571243]
mean_return: -30
