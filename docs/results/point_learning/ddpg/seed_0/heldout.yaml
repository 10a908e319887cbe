epoch: 12
seed: 1
episodes: 1000
success: 0.392
success_ci95: [0.3622102251883648, 0.42261635464451514]
collision: 0
clean_success: 0.392
clean_success_ci95: [0.3622102251883648, 0.42261635464451514]
