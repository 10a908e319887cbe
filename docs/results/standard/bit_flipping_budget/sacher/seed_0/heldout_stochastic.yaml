epoch: 60
seed: 1
episodes: 1000
success: 0.815
success_ci95: [0.7897439459386497, 0.8378451962154505]
collision: 0
clean_success: 0.815
clean_success_ci95: [0.7897439459386497, 0.8378451962154505]
mean_return: -7.675
