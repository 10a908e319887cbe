epoch: 40
seed: 1
episodes: 1000
success: 0.796
success_ci95: [0.769913574238833, 0.8198209847377185]
collision: 0
clean_success: 0.796
clean_success_ci95: [0.769913574238833, 0.8198209847377185]
mean_return: -4.526
