epoch: 40
seed: 1
episodes: 1000
success: 0.999
success_ci95: [0.9943574414020421, 0.9998234536293739]
collision: 0
clean_success: 0.999
clean_success_ci95: [0.9943574414020421, 0.9998234536293739]
mean_return: -1.174
