epoch: 150
seed: 1
episodes: 1000
success: 0.829
success_ci95: [0.8044158480970535, 0.8510661448194513]
collision: 0.143
clean_success: 0.716
clean_success_ci95: [0.6872658654245983, 0.7430809749096418]
collision_forced: 0.088
clean_success_unforced: 0.7850877192982456
