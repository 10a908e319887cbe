epoch: 40
seed: 1
episodes: 1000
success: 0.618
success_ci95: [0.5874883403629351, 0.6476085446344738]
collision: 0
clean_success: 0.618
clean_success_ci95: [0.5874883403629351, 0.6476085446344738]
mean_return: -8.497
