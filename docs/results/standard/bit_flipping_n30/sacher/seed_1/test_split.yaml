epoch: 120
seed: 20261224
episodes: 5000
success: 0.9996
success_ci95: [0.9985426134985768, 0.9998902987179225]
collision: 0
clean_success: 0.9996
clean_success_ci95: [0.9985426134985768, 0.9998902987179225]
mean_return: -0.0966
