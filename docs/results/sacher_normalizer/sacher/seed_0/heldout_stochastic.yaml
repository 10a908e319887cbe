epoch: 150
seed: 1
episodes: 1000
success: 0.828
success_ci95: [0.8033660485432, 0.8501235978902758]
collision: 0.229
clean_success: 0.64
clean_success_ci95: [0.609766237395941, 0.6691622702281036]
collision_forced: 0.088
clean_success_unforced: 0.7017543859649122
