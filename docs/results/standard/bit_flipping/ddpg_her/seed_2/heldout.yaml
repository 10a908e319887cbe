epoch: 40
seed: 1
episodes: 1000
success: 0.437
success_ci95: [0.40655624686835734, 0.4679259247008226]
collision: 0
clean_success: 0.437
clean_success_ci95: [0.40655624686835734, 0.4679259247008226]
mean_return: -12.667
