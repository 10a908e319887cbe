epoch: 40
seed: 1
episodes: 1000
success: 0.012
success_ci95: [0.006877647806403522, 0.02085726847549828]
collision: 0
clean_success: 0.012
clean_success_ci95: [0.006877647806403522, 0.02085726847549828]
mean_return: -9.915
