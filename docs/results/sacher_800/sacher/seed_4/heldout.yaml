epoch: 800
seed: 1
episodes: 1000
success: 0.983
success_ci95: [0.9729440411597701, 0.9893593101431837]
collision: 0.12
clean_success: 0.868
clean_success_ci95: [0.8456051419027083, 0.8875783638519231]
collision_forced: 0.088
clean_success_unforced: 0.9517543859649122
