epoch: 100
seed: 1
episodes: 1000
success: 0.998
success_ci95: [0.9927371921365079, 0.9994513564118793]
collision: 0.377
clean_success: 0.623
clean_success_ci95: [0.5925457108141824, 0.6525129065983711]
mean_return: -53.22399638659397
collision_forced: 0.094
clean_success_unforced: 0.6876379690949227
