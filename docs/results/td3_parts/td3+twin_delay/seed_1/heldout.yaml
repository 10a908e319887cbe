epoch: 60
seed: 1
episodes: 1000
success: 0.092
success_ci95: [0.07561389956796885, 0.11150873535624412]
collision: 0.286
clean_success: 0.067
clean_success_ci95: [0.053101919606623846, 0.08421205324186688]
collision_forced: 0.088
clean_success_unforced: 0.07346491228070176
