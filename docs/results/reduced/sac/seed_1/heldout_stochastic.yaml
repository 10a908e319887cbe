epoch: 60
seed: 1
episodes: 1000
success: 0.093
success_ci95: [0.07652372564174531, 0.11259125576549656]
collision: 0.279
clean_success: 0.065
clean_success_ci95: [0.051323770569062045, 0.0820055093133709]
collision_forced: 0.088
clean_success_unforced: 0.0712719298245614
