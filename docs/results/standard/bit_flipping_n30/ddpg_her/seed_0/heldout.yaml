epoch: 120
seed: 1
episodes: 1000
success: 0.093
success_ci95: [0.07652372564174531, 0.11259125576549656]
collision: 0
clean_success: 0.093
clean_success_ci95: [0.07652372564174531, 0.11259125576549656]
mean_return: -27.837
