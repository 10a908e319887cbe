epoch: 120
seed: 1
episodes: 1000
success: 0.998
success_ci95: [0.9927371921365079, 0.9994513564118793]
collision: 0
clean_success: 0.998
clean_success_ci95: [0.9927371921365079, 0.9994513564118793]
mean_return: -0.24
