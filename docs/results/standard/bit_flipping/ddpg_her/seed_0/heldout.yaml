epoch: 40
seed: 1
episodes: 1000
success: 0.35
success_ci95: [0.32106271005247566, 0.38008531749319086]
collision: 0
clean_success: 0.35
clean_success_ci95: [0.32106271005247566, 0.38008531749319086]
mean_return: -14.372
