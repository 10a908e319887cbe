epoch: 100
seed: 1
episodes: 1000
success: 0.999
success_ci95: [0.9943574414020421, 0.9998234536293739]
collision: 0.327
clean_success: 0.673
clean_success_ci95: [0.6433104519531344, 0.7013654896108635]
mean_return: -85.24511218566052
collision_forced: 0.094
clean_success_unforced: 0.7428256070640177
