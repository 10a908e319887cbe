epoch: 800
seed: 1
episodes: 1000
success: 0.96
success_ci95: [0.945990355878742, 0.9704890263145473]
collision: 0.119
clean_success: 0.852
clean_success_ci95: [0.828644950702635, 0.8726610113235342]
collision_forced: 0.088
clean_success_unforced: 0.9342105263157895
