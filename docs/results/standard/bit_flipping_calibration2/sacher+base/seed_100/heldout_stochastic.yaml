epoch: 60
seed: 1
episodes: 1000
success: 0.975
success_ci95: [0.9633547107321566, 0.9830098687065659]
collision: 0
clean_success: 0.975
clean_success_ci95: [0.9633547107321566, 0.9830098687065659]
mean_return: -4.356
