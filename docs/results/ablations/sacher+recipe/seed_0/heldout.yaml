epoch: 150
seed: 1
episodes: 1000
success: 0.88
success_ci95: [0.8583909241522872, 0.8987007393986909]
collision: 0.168
clean_success: 0.733
clean_success_ci95: [0.7047270990046101, 0.7594896315411211]
collision_forced: 0.088
clean_success_unforced: 0.8037280701754386
