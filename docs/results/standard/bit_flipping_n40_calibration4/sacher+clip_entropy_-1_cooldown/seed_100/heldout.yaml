epoch: 120
seed: 1
episodes: 1000
success: 0.918
success_ci95: [0.8993527833262955, 0.9334480465797805]
collision: 0
clean_success: 0.918
clean_success_ci95: [0.8993527833262955, 0.9334480465797805]
mean_return: -3.703
