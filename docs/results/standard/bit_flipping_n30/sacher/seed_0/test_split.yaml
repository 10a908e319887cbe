epoch: 120
seed: 20261224
episodes: 5000
success: 0.9954
success_ci95: [0.9931066129381813, 0.9969327479746563]
collision: 0
clean_success: 0.9954
clean_success_ci95: [0.9931066129381813, 0.9969327479746563]
mean_return: -0.264
