epoch: 800
seed: 20261224
episodes: 5000
success: 0.9622
success_ci95: [0.9565491209642681, 0.9671412153577214]
collision: 0.1242
clean_success: 0.8454
clean_success_ci95: [0.8351144532322674, 0.8551552182640874]
mean_return: -22.123163635668135
collision_forced: 0.0908
clean_success_unforced: 0.9298284205895293
