epoch: 60
seed: 1
episodes: 1000
success: 0.936
success_ci95: [0.9190992674988255, 0.9495637991017706]
collision: 0
clean_success: 0.936
clean_success_ci95: [0.9190992674988255, 0.9495637991017706]
mean_return: -5.357
