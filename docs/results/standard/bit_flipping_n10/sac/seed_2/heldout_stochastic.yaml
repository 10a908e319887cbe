epoch: 40
seed: 1
episodes: 1000
success: 0.015
success_ci95: [0.009110978804081668, 0.024600976926906798]
collision: 0
clean_success: 0.015
clean_success_ci95: [0.009110978804081668, 0.024600976926906798]
mean_return: -9.92
