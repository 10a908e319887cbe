epoch: 60
seed: 1
episodes: 1000
success: 0.228
success_ci95: [0.20306677294819994, 0.2550149836679421]
collision: 0.371
clean_success: 0.16
clean_success_ci95: [0.13858526208349012, 0.1840169336866874]
collision_forced: 0.088
clean_success_unforced: 0.17543859649122806
