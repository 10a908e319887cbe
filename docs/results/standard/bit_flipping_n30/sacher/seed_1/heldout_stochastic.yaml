epoch: 120
seed: 1
episodes: 1000
success: 0.953
success_ci95: [0.9380600619184715, 0.9644728948936155]
collision: 0
clean_success: 0.953
clean_success_ci95: [0.9380600619184715, 0.9644728948936155]
mean_return: -7.723
