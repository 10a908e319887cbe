epoch: 40
seed: 1
episodes: 1000
success: 0.849
success_ci95: [0.8254750432083057, 0.8698538793687768]
collision: 0
clean_success: 0.849
clean_success_ci95: [0.8254750432083057, 0.8698538793687768]
mean_return: -2.768
