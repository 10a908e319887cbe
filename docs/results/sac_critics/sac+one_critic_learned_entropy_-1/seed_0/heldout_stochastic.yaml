epoch: 60
seed: 1
episodes: 1000
success: 0.217
success_ci95: [0.19256080207751963, 0.24360514322530458]
collision: 0.387
clean_success: 0.152
clean_success_ci95: [0.13108250256297901, 0.17558092134296735]
collision_forced: 0.088
clean_success_unforced: 0.16666666666666666
