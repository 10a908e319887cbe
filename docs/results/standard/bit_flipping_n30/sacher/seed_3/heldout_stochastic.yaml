epoch: 120
seed: 1
episodes: 1000
success: 0.945
success_ci95: [0.9290916123226243, 0.9575025726252315]
collision: 0
clean_success: 0.945
clean_success_ci95: [0.9290916123226243, 0.9575025726252315]
mean_return: -8.361
