epoch: 40
seed: 1
episodes: 1000
success: 0.016
success_ci95: [0.009872242002277388, 0.02583206021173997]
collision: 0
clean_success: 0.016
clean_success_ci95: [0.009872242002277388, 0.02583206021173997]
mean_return: -9.93
