epoch: 400
seed: 1
episodes: 1000
success: 0.962
success_ci95: [0.9482730796686497, 0.9721909954906974]
collision: 0.137
clean_success: 0.845
clean_success_ci95: [0.821253161260159, 0.866106375384808]
collision_forced: 0.088
clean_success_unforced: 0.9265350877192983
