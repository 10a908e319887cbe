epoch: 120
seed: 1
episodes: 1000
success: 0.155
success_ci95: [0.13389362461519208, 0.17874683873984096]
collision: 0
clean_success: 0.155
clean_success_ci95: [0.13389362461519208, 0.17874683873984096]
mean_return: -25.937
