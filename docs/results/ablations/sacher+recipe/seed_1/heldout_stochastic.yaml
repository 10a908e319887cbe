epoch: 150
seed: 1
episodes: 1000
success: 0.902
success_ci95: [0.882005297700964, 0.9189179884766496]
collision: 0.149
clean_success: 0.774
clean_success_ci95: [0.7470576210232625, 0.7988453153266535]
collision_forced: 0.088
clean_success_unforced: 0.8486842105263158
