epoch: 60
seed: 1
episodes: 1000
success: 0.966
success_ci95: [0.9528648097546889, 0.9755686513367737]
collision: 0
clean_success: 0.966
clean_success_ci95: [0.9528648097546889, 0.9755686513367737]
mean_return: -3.724
