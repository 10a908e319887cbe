epoch: 40
seed: 1
episodes: 1000
success: 0.339
success_ci95: [0.3103265911536923, 0.36890562507865643]
collision: 0
clean_success: 0.339
clean_success_ci95: [0.3103265911536923, 0.36890562507865643]
mean_return: -14.277
