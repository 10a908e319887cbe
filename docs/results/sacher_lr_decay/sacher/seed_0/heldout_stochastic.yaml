epoch: 400
seed: 1
episodes: 1000
success: 0.973
success_ci95: [0.9610012692469598, 0.9813786172257051]
collision: 0.134
clean_success: 0.848
clean_success_ci95: [0.8244190786570326, 0.868917497437021]
collision_forced: 0.088
clean_success_unforced: 0.9298245614035088
