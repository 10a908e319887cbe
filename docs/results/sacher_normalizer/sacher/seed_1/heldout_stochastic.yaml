epoch: 150
seed: 1
episodes: 1000
success: 0.884
success_ci95: [0.8626667265227275, 0.9023943229603661]
collision: 0.236
clean_success: 0.687
clean_success_ci95: [0.6575897312800101, 0.7149790610463924]
collision_forced: 0.088
clean_success_unforced: 0.7532894736842105
