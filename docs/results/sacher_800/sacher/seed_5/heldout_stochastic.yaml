epoch: 800
seed: 1
episodes: 1000
success: 0.954
success_ci95: [0.9391877960583809, 0.9653375072367351]
collision: 0.117
clean_success: 0.846
clean_success_ci95: [0.8223081403024968, 0.8670437428254991]
collision_forced: 0.088
clean_success_unforced: 0.9276315789473685
