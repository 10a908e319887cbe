epoch: 120
seed: 1
episodes: 1000
success: 0.977
success_ci95: [0.9657235493377733, 0.9846257230670071]
collision: 0
clean_success: 0.977
clean_success_ci95: [0.9657235493377733, 0.9846257230670071]
mean_return: -1.186
