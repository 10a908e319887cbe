epoch: 400
seed: 1
episodes: 1000
success: 0.943
success_ci95: [0.9268629323405141, 0.9557465596412841]
collision: 0.107
clean_success: 0.839
clean_success_ci95: [0.8149299903062807, 0.860475467440513]
collision_forced: 0.088
clean_success_unforced: 0.9199561403508771
