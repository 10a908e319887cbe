epoch: 60
seed: 1
episodes: 1000
success: 0.06
success_ci95: [0.04689647267593196, 0.07647107479135655]
collision: 0.251
clean_success: 0.039
clean_success_ci95: [0.02865896090418048, 0.05286931041950135]
collision_forced: 0.088
clean_success_unforced: 0.04276315789473684
