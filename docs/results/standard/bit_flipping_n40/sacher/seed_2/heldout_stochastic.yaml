epoch: 120
seed: 1
episodes: 1000
success: 0.814
success_ci95: [0.7886979748203968, 0.8368988208506745]
collision: 0
clean_success: 0.814
clean_success_ci95: [0.7886979748203968, 0.8368988208506745]
mean_return: -18.262
