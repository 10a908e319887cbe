epoch: 40
seed: 20261224
episodes: 5000
success: 0.996
success_ci95: [0.9938293823892882, 0.9974090572812152]
collision: 0
clean_success: 0.996
clean_success_ci95: [0.9938293823892882, 0.9974090572812152]
mean_return: -0.2024
