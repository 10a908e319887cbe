epoch: 60
seed: 1
episodes: 1000
success: 0.103
success_ci95: [0.08565481000508716, 0.1233836362324436]
collision: 0.222
clean_success: 0.076
clean_success_ci95: [0.06114944807170235, 0.0940956431240484]
collision_forced: 0.088
clean_success_unforced: 0.08333333333333333
