epoch: 600
seed: 1
episodes: 1000
success: 0.991
success_ci95: [0.982984183834662, 0.9952579393325229]
collision: 0.121
clean_success: 0.873
clean_success_ci95: [0.8509252474282143, 0.8922199907415616]
collision_forced: 0.088
clean_success_unforced: 0.9572368421052632
