epoch: 120
seed: 1
episodes: 1000
success: 0.997
success_ci95: [0.9912169859464969, 0.9989792161188614]
collision: 0
clean_success: 0.997
clean_success_ci95: [0.9912169859464969, 0.9989792161188614]
mean_return: -0.182
