epoch: 120
seed: 20261224
episodes: 5000
success: 0.9976
success_ci95: [0.9958094485806921, 0.9986265344435872]
collision: 0
clean_success: 0.9976
clean_success_ci95: [0.9958094485806921, 0.9986265344435872]
mean_return: -0.2412
