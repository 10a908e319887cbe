epoch: 40
seed: 1
episodes: 1000
success: 0.836
success_ci95: [0.8117726060331938, 0.857655812264513]
collision: 0
clean_success: 0.836
clean_success_ci95: [0.8117726060331938, 0.857655812264513]
mean_return: -2.907
