epoch: 120
seed: 1
episodes: 1000
success: 0.971
success_ci95: [0.9586616416633058, 0.9797335518433012]
collision: 0
clean_success: 0.971
clean_success_ci95: [0.9586616416633058, 0.9797335518433012]
mean_return: -7.057
