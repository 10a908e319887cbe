epoch: 30
seed: 1
episodes: 200
success: 0.985
success_ci95: [0.9568342712073097, 0.9948857622067417]
collision: 0
clean_success: 0.985
clean_success_ci95: [0.9568342712073097, 0.9948857622067417]
