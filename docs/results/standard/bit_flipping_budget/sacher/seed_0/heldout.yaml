epoch: 60
seed: 1
episodes: 1000
success: 0.985
success_ci95: [0.9753990230730932, 0.9908890211959184]
collision: 0
clean_success: 0.985
clean_success_ci95: [0.9753990230730932, 0.9908890211959184]
mean_return: -0.622
