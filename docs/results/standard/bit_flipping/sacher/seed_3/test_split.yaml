epoch: 40
seed: 20261224
episodes: 5000
success: 0.773
success_ci95: [0.7611820861848742, 0.7843987485531247]
collision: 0
clean_success: 0.773
clean_success_ci95: [0.7611820861848742, 0.7843987485531247]
mean_return: -4.9514
