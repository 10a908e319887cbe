epoch: 60
seed: 1
episodes: 1000
success: 0.91
success_ci95: [0.8906582073569279, 0.926203850684917]
collision: 0
clean_success: 0.91
clean_success_ci95: [0.8906582073569279, 0.926203850684917]
mean_return: -6.15
