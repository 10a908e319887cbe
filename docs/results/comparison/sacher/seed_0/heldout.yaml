epoch: 400
seed: 1
episodes: 1000
success: 0.966
success_ci95: [0.9528648097546889, 0.9755686513367737]
collision: 0.14
clean_success: 0.841
clean_success_ci95: [0.8170364534597756, 0.8623536972530759]
collision_forced: 0.088
clean_success_unforced: 0.9221491228070176
