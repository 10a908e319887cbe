epoch: 60
seed: 1
episodes: 1000
success: 0.58
success_ci95: [0.5491604008010915, 0.6102273178412196]
collision: 0.354
clean_success: 0.378
clean_success_ci95: [0.34846769603702693, 0.4084660330334485]
collision_forced: 0.088
clean_success_unforced: 0.4144736842105263
