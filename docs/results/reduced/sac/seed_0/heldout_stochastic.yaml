epoch: 60
seed: 1
episodes: 1000
success: 0.065
success_ci95: [0.051323770569062045, 0.0820055093133709]
collision: 0.25
clean_success: 0.039
clean_success_ci95: [0.02865896090418048, 0.05286931041950135]
collision_forced: 0.088
clean_success_unforced: 0.04276315789473684
