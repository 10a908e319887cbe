epoch: 120
seed: 1
episodes: 1000
success: 0.233
success_ci95: [0.20785061925196213, 0.2601928697793244]
collision: 0.273
clean_success: 0.159
clean_success_ci95: [0.1376463027469242, 0.18296354654022445]
collision_forced: 0.088
clean_success_unforced: 0.17434210526315788
