epoch: 60
seed: 1
episodes: 1000
success: 0.94
success_ci95: [0.9235289252086434, 0.953103527324068]
collision: 0
clean_success: 0.94
clean_success_ci95: [0.9235289252086434, 0.953103527324068]
mean_return: -1.462
