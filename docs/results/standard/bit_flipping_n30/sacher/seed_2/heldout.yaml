epoch: 120
seed: 1
episodes: 1000
success: 0.994
success_ci95: [0.9869718317581478, 0.9972473308581237]
collision: 0
clean_success: 0.994
clean_success_ci95: [0.9869718317581478, 0.9972473308581237]
mean_return: -0.41
