epoch: 60
seed: 1
episodes: 1000
success: 0.151
success_ci95: [0.13014612063122316, 0.17452495679169433]
collision: 0.359
clean_success: 0.103
clean_success_ci95: [0.08565481000508716, 0.1233836362324436]
collision_forced: 0.088
clean_success_unforced: 0.11293859649122807
