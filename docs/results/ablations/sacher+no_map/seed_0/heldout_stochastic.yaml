epoch: 150
seed: 1
episodes: 1000
success: 0.8
success_ci95: [0.7740810353518655, 0.8236229095568015]
collision: 0.297
clean_success: 0.546
clean_success_ci95: [0.5150242420441904, 0.5766236961751385]
collision_forced: 0.088
clean_success_unforced: 0.5986842105263158
