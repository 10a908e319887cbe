epoch: 400
seed: 1
episodes: 1000
success: 0.967
success_ci95: [0.9540187355329184, 0.9764070720415732]
collision: 0.131
clean_success: 0.845
clean_success_ci95: [0.821253161260159, 0.866106375384808]
collision_forced: 0.088
clean_success_unforced: 0.9265350877192983
