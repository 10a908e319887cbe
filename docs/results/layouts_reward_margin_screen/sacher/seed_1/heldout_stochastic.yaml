epoch: 100
seed: 1
episodes: 1000
success: 0.999
success_ci95: [0.9943574414020421, 0.9998234536293739]
collision: 0.314
clean_success: 0.686
clean_success_ci95: [0.6565687920179984, 0.7140076538253751]
mean_return: -85.88178397130035
collision_forced: 0.094
clean_success_unforced: 0.7571743929359823
