epoch: 40
seed: 1
episodes: 1000
success: 0.97
success_ci95: [0.9574965858524128, 0.9789062611711653]
collision: 0
clean_success: 0.97
clean_success_ci95: [0.9574965858524128, 0.9789062611711653]
mean_return: -8.03245547221601
