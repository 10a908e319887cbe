epoch: 40
seed: 1
episodes: 1000
success: 0.87
success_ci95: [0.8477319733455312, 0.8894362253751581]
collision: 0
clean_success: 0.87
clean_success_ci95: [0.8477319733455312, 0.8894362253751581]
