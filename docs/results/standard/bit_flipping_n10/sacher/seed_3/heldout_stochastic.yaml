epoch: 40
seed: 1
episodes: 1000
success: 1
success_ci95: [0.996173241514445, 1]
collision: 0
clean_success: 1
clean_success_ci95: [0.996173241514445, 1]
mean_return: -1.268
