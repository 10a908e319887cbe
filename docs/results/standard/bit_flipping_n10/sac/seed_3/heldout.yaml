epoch: 40
seed: 1
episodes: 1000
success: 0.013
success_ci95: [0.0076128203893510256, 0.022114442375579666]
collision: 0
clean_success: 0.013
clean_success_ci95: [0.0076128203893510256, 0.022114442375579666]
mean_return: -9.932
