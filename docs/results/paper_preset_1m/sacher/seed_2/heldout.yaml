epoch: 120
seed: 1
episodes: 1000
success: 0.252
success_ci95: [0.22607471123809428, 0.279823360970741]
collision: 0.249
clean_success: 0.191
clean_success_ci95: [0.16783693231549512, 0.216528004428578]
collision_forced: 0.088
clean_success_unforced: 0.20942982456140352
