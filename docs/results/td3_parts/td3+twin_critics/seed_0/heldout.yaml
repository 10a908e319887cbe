epoch: 60
seed: 1
episodes: 1000
success: 0.039
success_ci95: [0.02865896090418048, 0.05286931041950135]
collision: 0.249
clean_success: 0.029
clean_success_ci95: [0.02026644815669875, 0.04133835833669418]
collision_forced: 0.088
clean_success_unforced: 0.03179824561403509
