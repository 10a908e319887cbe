epoch: 60
seed: 1
episodes: 1000
success: 0.962
success_ci95: [0.9482730796686497, 0.9721909954906974]
collision: 0
clean_success: 0.962
clean_success_ci95: [0.9482730796686497, 0.9721909954906974]
mean_return: -1.093
