epoch: 150
seed: 1
episodes: 1000
success: 0.796
success_ci95: [0.769913574238833, 0.8198209847377185]
collision: 0.3
clean_success: 0.538
clean_success_ci95: [0.5070132970793998, 0.5686958692756982]
collision_forced: 0.088
clean_success_unforced: 0.5899122807017544
