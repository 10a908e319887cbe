epoch: 60
seed: 1
episodes: 1000
success: 0.138
success_ci95: [0.11800457326997434, 0.16076599987356766]
collision: 0.351
clean_success: 0.084
clean_success_ci95: [0.0683588136777643, 0.10282504938221758]
collision_forced: 0.088
clean_success_unforced: 0.09210526315789473
