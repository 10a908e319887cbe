epoch: 600
seed: 1
episodes: 1000
success: 0.98
success_ci95: [0.9693099947702822, 0.987016317083585]
collision: 0.127
clean_success: 0.864
clean_success_ci95: [0.8413561843721774, 0.8838579354503385]
collision_forced: 0.088
clean_success_unforced: 0.9473684210526315
