epoch: 12
seed: 1
episodes: 1000
success: 0.942
success_ci95: [0.9257504237337675, 0.9548667217650018]
collision: 0
clean_success: 0.942
clean_success_ci95: [0.9257504237337675, 0.9548667217650018]
