epoch: 40
seed: 20261224
episodes: 5000
success: 0.8746
success_ci95: [0.8651319890733773, 0.883492848629386]
collision: 0
clean_success: 0.8746
clean_success_ci95: [0.8651319890733773, 0.883492848629386]
mean_return: -2.8378
