epoch: 150
seed: 1
episodes: 1000
success: 0.824
success_ci95: [0.7991696851594058, 0.8463505753419543]
collision: 0.139
clean_success: 0.709
clean_success_ci95: [0.6800901976568503, 0.7363102172961875]
collision_forced: 0.088
clean_success_unforced: 0.7774122807017544
