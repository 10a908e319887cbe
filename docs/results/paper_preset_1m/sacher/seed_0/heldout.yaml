epoch: 120
seed: 1
episodes: 1000
success: 0.235
success_ci95: [0.20976558842625362, 0.2622625935710906]
collision: 0.27
clean_success: 0.159
clean_success_ci95: [0.1376463027469242, 0.18296354654022445]
collision_forced: 0.088
clean_success_unforced: 0.17434210526315788
