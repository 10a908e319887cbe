epoch: 600
seed: 1
episodes: 1000
success: 0.972
success_ci95: [0.9598298168024069, 0.9805577231872291]
collision: 0.118
clean_success: 0.862
clean_success_ci95: [0.8392340001264323, 0.8819954267300257]
collision_forced: 0.088
clean_success_unforced: 0.9451754385964912
