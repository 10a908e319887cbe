epoch: 60
seed: 20261224
episodes: 5000
success: 0.9904
success_ci95: [0.9872957130291049, 0.992751324903183]
collision: 0
clean_success: 0.9904
clean_success_ci95: [0.9872957130291049, 0.992751324903183]
mean_return: -0.4614
