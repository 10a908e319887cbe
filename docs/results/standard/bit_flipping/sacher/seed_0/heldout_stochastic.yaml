epoch: 40
seed: 1
episodes: 1000
success: 0.882
success_ci95: [0.8605279149182592, 0.9005484415987768]
collision: 0
clean_success: 0.882
clean_success_ci95: [0.8605279149182592, 0.9005484415987768]
