epoch: 120
seed: 20261224
episodes: 5000
success: 0.9956
success_ci95: [0.9933466185850587, 0.9970924352470009]
collision: 0
clean_success: 0.9956
clean_success_ci95: [0.9933466185850587, 0.9970924352470009]
mean_return: -0.3526
