epoch: 400
seed: 1
episodes: 1000
success: 0.966
success_ci95: [0.9528648097546889, 0.9755686513367737]
collision: 0.128
clean_success: 0.854
clean_success_ci95: [0.8307599284226275, 0.8745307265695994]
collision_forced: 0.088
clean_success_unforced: 0.9364035087719298
