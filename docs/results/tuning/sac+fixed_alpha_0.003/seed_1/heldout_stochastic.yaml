epoch: 60
seed: 1
episodes: 1000
success: 0.099
success_ci95: [0.08199544136866538, 0.11907361893674984]
collision: 0.251
clean_success: 0.069
clean_success_ci95: [0.054883945585911253, 0.08641472022863728]
collision_forced: 0.088
clean_success_unforced: 0.0756578947368421
