epoch: 150
seed: 1
episodes: 1000
success: 0.943
success_ci95: [0.9268629323405141, 0.9557465596412841]
collision: 0.178
clean_success: 0.782
clean_success_ci95: [0.7553565227948386, 0.8064851854193084]
collision_forced: 0.088
clean_success_unforced: 0.8574561403508771
