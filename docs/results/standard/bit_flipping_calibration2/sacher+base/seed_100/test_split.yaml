epoch: 60
seed: 20261224
episodes: 5000
success: 0.9436
success_ci95: [0.9368584836941273, 0.9496604111402182]
collision: 0
clean_success: 0.9436
clean_success_ci95: [0.9368584836941273, 0.9496604111402182]
mean_return: -1.3892
