epoch: 60
seed: 1
episodes: 1000
success: 0.093
success_ci95: [0.07652372564174531, 0.11259125576549656]
collision: 0.26
clean_success: 0.056
clean_success_ci95: [0.043374813385441996, 0.07202334814973096]
collision_forced: 0.088
clean_success_unforced: 0.06140350877192982
