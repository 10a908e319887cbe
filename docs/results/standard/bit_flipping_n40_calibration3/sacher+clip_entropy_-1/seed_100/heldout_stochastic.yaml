epoch: 80
seed: 1
episodes: 1000
success: 0.438
success_ci95: [0.40754465643825316, 0.4689298616139557]
collision: 0
clean_success: 0.438
clean_success_ci95: [0.40754465643825316, 0.4689298616139557]
mean_return: -29.795
