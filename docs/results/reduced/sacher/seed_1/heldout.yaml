epoch: 60
seed: 1
episodes: 1000
success: 0.774
success_ci95: [0.7470576210232625, 0.7988453153266535]
collision: 0.385
clean_success: 0.476
clean_success_ci95: [0.4451969584283181, 0.5069867259789885]
collision_forced: 0.088
clean_success_unforced: 0.5219298245614035
