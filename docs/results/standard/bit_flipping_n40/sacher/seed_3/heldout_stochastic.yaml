epoch: 120
seed: 1
episodes: 1000
success: 0.743
success_ci95: [0.7150222127820682, 0.769117982593952]
collision: 0
clean_success: 0.743
clean_success_ci95: [0.7150222127820682, 0.769117982593952]
mean_return: -20.759
