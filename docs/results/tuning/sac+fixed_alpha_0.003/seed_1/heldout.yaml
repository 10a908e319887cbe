epoch: 60
seed: 1
episodes: 1000
success: 0.097
success_ci95: [0.08016916179032305, 0.1169152055490344]
collision: 0.251
clean_success: 0.067
clean_success_ci95: [0.053101919606623846, 0.08421205324186688]
collision_forced: 0.088
clean_success_unforced: 0.07346491228070176
