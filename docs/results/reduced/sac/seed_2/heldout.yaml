epoch: 60
seed: 1
episodes: 1000
success: 0.092
success_ci95: [0.07561389956796885, 0.11150873535624412]
collision: 0.259
clean_success: 0.054
clean_success_ci95: [0.04162131372306273, 0.06979215484605245]
collision_forced: 0.088
clean_success_unforced: 0.05921052631578947
