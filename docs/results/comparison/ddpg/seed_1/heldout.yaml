epoch: 400
seed: 1
episodes: 1000
success: 0.301
success_ci95: [0.2733762104461901, 0.3301468394310608]
collision: 0.167
clean_success: 0.269
clean_success_ci95: [0.24243819128491245, 0.297329771135414]
collision_forced: 0.088
clean_success_unforced: 0.2949561403508772
