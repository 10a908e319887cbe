epoch: 60
seed: 1
episodes: 1000
success: 0.991
success_ci95: [0.982984183834662, 0.9952579393325229]
collision: 0
clean_success: 0.991
clean_success_ci95: [0.982984183834662, 0.9952579393325229]
mean_return: -0.475
