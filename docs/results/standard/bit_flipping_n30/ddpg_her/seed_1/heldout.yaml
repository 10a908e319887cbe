epoch: 120
seed: 1
episodes: 1000
success: 0.098
success_ci95: [0.08108201152335034, 0.11799470229903597]
collision: 0
clean_success: 0.098
clean_success_ci95: [0.08108201152335034, 0.11799470229903597]
mean_return: -27.637
