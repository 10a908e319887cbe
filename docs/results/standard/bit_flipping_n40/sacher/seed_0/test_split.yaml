epoch: 120
seed: 20261224
episodes: 5000
success: 0.9162
success_ci95: [0.9081964487693074, 0.9235645161316272]
collision: 0
clean_success: 0.9162
clean_success_ci95: [0.9081964487693074, 0.9235645161316272]
mean_return: -3.8384
