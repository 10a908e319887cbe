epoch: 400
seed: 1
episodes: 1000
success: 0.208
success_ci95: [0.18398469578238077, 0.2342501311731834]
collision: 0.121
clean_success: 0.183
clean_success_ci95: [0.16026284116890502, 0.20816332371093696]
collision_forced: 0.088
clean_success_unforced: 0.20065789473684212
