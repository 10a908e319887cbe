epoch: 40
seed: 1
episodes: 1000
success: 0.996
success_ci95: [0.9897604437227377, 0.9984434118595916]
collision: 0
clean_success: 0.996
clean_success_ci95: [0.9897604437227377, 0.9984434118595916]
