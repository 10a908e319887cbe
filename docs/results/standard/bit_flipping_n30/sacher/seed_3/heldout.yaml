epoch: 120
seed: 1
episodes: 1000
success: 0.995
success_ci95: [0.9883490446266249, 0.9978624644726756]
collision: 0
clean_success: 0.995
clean_success_ci95: [0.9883490446266249, 0.9978624644726756]
mean_return: -0.312
