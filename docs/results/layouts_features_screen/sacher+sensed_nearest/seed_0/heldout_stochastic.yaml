epoch: 100
seed: 1
episodes: 1000
success: 0.982
success_ci95: [0.9717267448294926, 0.9885842599904322]
collision: 0.408
clean_success: 0.583
clean_success_ci95: [0.5521794617220657, 0.6131852963693321]
mean_return: -61.55096363913326
collision_forced: 0.094
clean_success_unforced: 0.6434878587196468
