epoch: 400
seed: 1
episodes: 1000
success: 0.285
success_ci95: [0.25788577698507104, 0.3137597291637176]
collision: 0.158
clean_success: 0.244
clean_success_ci95: [0.2183928321652609, 0.2715664681793434]
collision_forced: 0.088
clean_success_unforced: 0.2675438596491228
