epoch: 600
seed: 1
episodes: 1000
success: 0.978
success_ci95: [0.9669143266526004, 0.985427292235209]
collision: 0.127
clean_success: 0.858
clean_success_ci95: [0.8349940829788968, 0.8782659579454458]
collision_forced: 0.088
clean_success_unforced: 0.9407894736842105
