epoch: 60
seed: 20261224
episodes: 5000
success: 0.12
success_ci95: [0.11128315138625093, 0.1293003020919925]
collision: 0.3148
clean_success: 0.0788
clean_success_ci95: [0.07165124302171341, 0.08659546909680271]
mean_return: -64.44087369842282
collision_forced: 0.0908
clean_success_unforced: 0.08666959964804223
