epoch: 12
seed: 20261224
episodes: 5000
success: 0.974
success_ci95: [0.9692118917750088, 0.978060326781077]
collision: 0
clean_success: 0.974
clean_success_ci95: [0.9692118917750088, 0.978060326781077]
mean_return: -10.4212
