epoch: 30
seed: 1
episodes: 200
success: 1
success_ci95: [0.9811546736227335, 1]
collision: 0
clean_success: 1
clean_success_ci95: [0.9811546736227335, 1]
mean_return: 93.87058045737234
