epoch: 120
seed: 1
episodes: 1000
success: 0.767
success_ci95: [0.7398071302206757, 0.792149380748038]
collision: 0
clean_success: 0.767
clean_success_ci95: [0.7398071302206757, 0.792149380748038]
mean_return: -19.468
