epoch: 40
seed: 1
episodes: 1000
success: 0.906
success_ci95: [0.8863268456834931, 0.9225658264262363]
collision: 0
clean_success: 0.906
clean_success_ci95: [0.8863268456834931, 0.9225658264262363]
mean_return: -6.535
