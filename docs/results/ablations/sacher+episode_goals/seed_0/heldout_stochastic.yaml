epoch: 150
seed: 1
episodes: 1000
success: 0.776
success_ci95: [0.7491310659769607, 0.8007565633390129]
collision: 0.145
clean_success: 0.659
clean_success_ci95: [0.6290604090928602, 0.6877226817087334]
collision_forced: 0.088
clean_success_unforced: 0.7225877192982456
