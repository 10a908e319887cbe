epoch: 40
seed: 1
episodes: 1000
success: 0.841
success_ci95: [0.8170364534597756, 0.8623536972530759]
collision: 0
clean_success: 0.841
clean_success_ci95: [0.8170364534597756, 0.8623536972530759]
mean_return: -5.97
