epoch: 60
seed: 1
episodes: 1000
success: 0.161
success_ci95: [0.13952453255948705, 0.18507000969371934]
collision: 0.349
clean_success: 0.105
clean_success_ci95: [0.08748778261441682, 0.1255353565891717]
collision_forced: 0.088
clean_success_unforced: 0.11513157894736842
