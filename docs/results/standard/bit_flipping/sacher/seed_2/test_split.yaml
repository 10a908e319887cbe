epoch: 40
seed: 20261224
episodes: 5000
success: 0.8536
success_ci95: [0.8435300136679346, 0.8631270675165211]
collision: 0
clean_success: 0.8536
clean_success_ci95: [0.8435300136679346, 0.8631270675165211]
mean_return: -3.3224
