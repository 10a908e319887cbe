epoch: 60
seed: 1
episodes: 1000
success: 0.586
success_ci95: [0.5551996791811112, 0.6161421183593733]
collision: 0.36
clean_success: 0.375
clean_success_ci95: [0.345526294232981, 0.40543039538840775]
collision_forced: 0.088
clean_success_unforced: 0.41118421052631576
