epoch: 400
seed: 1
episodes: 1000
success: 0.33
success_ci95: [0.3015555405204304, 0.35974555736465835]
collision: 0.185
clean_success: 0.288
clean_success_ci95: [0.2607870341550728, 0.3168355114428025]
collision_forced: 0.088
clean_success_unforced: 0.3157894736842105
