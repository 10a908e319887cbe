epoch: 120
seed: 20261224
episodes: 5000
success: 0.9298
success_ci95: [0.9223835557535042, 0.9365565276545248]
collision: 0
clean_success: 0.9298
clean_success_ci95: [0.9223835557535042, 0.9365565276545248]
mean_return: -3.2548
