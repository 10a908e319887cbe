epoch: 60
seed: 1
episodes: 1000
success: 0.976
success_ci95: [0.9645370943883885, 0.9838198315333629]
collision: 0
clean_success: 0.976
clean_success_ci95: [0.9645370943883885, 0.9838198315333629]
mean_return: -0.702
