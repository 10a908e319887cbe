epoch: 60
seed: 1
episodes: 1000
success: 0.048
success_ci95: [0.036393301020807914, 0.06306608865013393]
collision: 0.246
clean_success: 0.026
clean_success_ci95: [0.017803938201616326, 0.03782382884268993]
collision_forced: 0.088
clean_success_unforced: 0.02850877192982456
