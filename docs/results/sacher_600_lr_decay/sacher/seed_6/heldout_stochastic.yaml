epoch: 600
seed: 1
episodes: 1000
success: 0.982
success_ci95: [0.9717267448294926, 0.9885842599904322]
collision: 0.112
clean_success: 0.876
clean_success_ci95: [0.8541222509908473, 0.8950000266280154]
collision_forced: 0.088
clean_success_unforced: 0.9605263157894737
