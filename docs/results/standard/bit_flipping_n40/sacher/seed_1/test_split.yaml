epoch: 120
seed: 20261224
episodes: 5000
success: 0.9666
success_ci95: [0.9612504836707537, 0.9712330968741191]
collision: 0
clean_success: 0.9666
clean_success_ci95: [0.9612504836707537, 0.9712330968741191]
mean_return: -1.5948
