epoch: 60
seed: 1
episodes: 1000
success: 0.667
success_ci95: [0.6371997660141808, 0.6955220966516438]
collision: 0.355
clean_success: 0.415
clean_success_ci95: [0.3848433602464026, 0.4458071886961417]
collision_forced: 0.088
clean_success_unforced: 0.4550438596491228
