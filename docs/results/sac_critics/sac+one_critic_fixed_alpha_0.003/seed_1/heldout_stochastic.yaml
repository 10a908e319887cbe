epoch: 60
seed: 1
episodes: 1000
success: 0.115
success_ci95: [0.09668343178743777, 0.1362631722464397]
collision: 0.328
clean_success: 0.073
clean_success_ci95: [0.05845902621241335, 0.0908090255342507]
collision_forced: 0.088
clean_success_unforced: 0.0800438596491228
