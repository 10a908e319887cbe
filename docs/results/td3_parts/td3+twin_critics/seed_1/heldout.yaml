epoch: 60
seed: 1
episodes: 1000
success: 0.107
success_ci95: [0.08932287430802001, 0.1276849578616263]
collision: 0.29
clean_success: 0.067
clean_success_ci95: [0.053101919606623846, 0.08421205324186688]
collision_forced: 0.088
clean_success_unforced: 0.07346491228070176
