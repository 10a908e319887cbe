epoch: 60
seed: 20261224
episodes: 5000
success: 0.9638
success_ci95: [0.9582563043540389, 0.9686315753217263]
collision: 0
clean_success: 0.9638
clean_success_ci95: [0.9582563043540389, 0.9686315753217263]
mean_return: -1.0354
