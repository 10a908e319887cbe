epoch: 400
seed: 1
episodes: 1000
success: 0.944
success_ci95: [0.927976651850269, 0.9566251866145581]
collision: 0.108
clean_success: 0.84
clean_success_ci95: [0.8159830663133126, 0.8614147379165099]
collision_forced: 0.088
clean_success_unforced: 0.9210526315789473
