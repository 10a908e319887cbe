epoch: 120
seed: 1
episodes: 1000
success: 0.741
success_ci95: [0.7129617374007885, 0.7671937650091739]
collision: 0
clean_success: 0.741
clean_success_ci95: [0.7129617374007885, 0.7671937650091739]
mean_return: -20.449
