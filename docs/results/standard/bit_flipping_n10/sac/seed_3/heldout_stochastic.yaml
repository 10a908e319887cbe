epoch: 40
seed: 1
episodes: 1000
success: 0.017
success_ci95: [0.010640689856816328, 0.027055958840229925]
collision: 0
clean_success: 0.017
clean_success_ci95: [0.010640689856816328, 0.027055958840229925]
mean_return: -9.936
