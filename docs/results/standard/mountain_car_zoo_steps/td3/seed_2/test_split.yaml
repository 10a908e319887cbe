epoch: 30
seed: 20261224
episodes: 5000
success: 1
success_ci95: [0.9992322980549431, 1]
collision: 0
clean_success: 1
clean_success_ci95: [0.9992322980549431, 1]
mean_return: 93.82399300135748
