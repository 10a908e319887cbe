epoch: 60
seed: 1
episodes: 1000
success: 0.874
success_ci95: [0.8519904953398139, 0.8931470893129909]
collision: 0
clean_success: 0.874
clean_success_ci95: [0.8519904953398139, 0.8931470893129909]
mean_return: -6.758
