epoch: 150
seed: 1
episodes: 1000
success: 0.906
success_ci95: [0.8863268456834931, 0.9225658264262363]
collision: 0.148
clean_success: 0.776
clean_success_ci95: [0.7491310659769607, 0.8007565633390129]
collision_forced: 0.088
clean_success_unforced: 0.8508771929824561
