epoch: 120
seed: 20261224
episodes: 5000
success: 0.9978
success_ci95: [0.9960645913506401, 0.9987710845928612]
collision: 0
clean_success: 0.9978
clean_success_ci95: [0.9960645913506401, 0.9987710845928612]
mean_return: -0.2162
