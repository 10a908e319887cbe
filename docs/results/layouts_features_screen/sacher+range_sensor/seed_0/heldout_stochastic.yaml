epoch: 100
seed: 1
episodes: 1000
success: 0.982
success_ci95: [0.9717267448294926, 0.9885842599904322]
collision: 0.302
clean_success: 0.693
clean_success_ci95: [0.6637186226479856, 0.72080424857659]
mean_return: -44.82640108038514
collision_forced: 0.094
clean_success_unforced: 0.7649006622516556
