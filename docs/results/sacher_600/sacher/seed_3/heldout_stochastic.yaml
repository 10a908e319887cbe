epoch: 600
seed: 1
episodes: 1000
success: 0.994
success_ci95: [0.9869718317581478, 0.9972473308581237]
collision: 0.123
clean_success: 0.873
clean_success_ci95: [0.8509252474282143, 0.8922199907415616]
collision_forced: 0.088
clean_success_unforced: 0.9572368421052632
