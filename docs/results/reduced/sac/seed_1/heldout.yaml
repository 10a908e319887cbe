epoch: 60
seed: 1
episodes: 1000
success: 0.1
success_ci95: [0.08290944359309571, 0.1201519631953484]
collision: 0.276
clean_success: 0.07
clean_success_ci95: [0.05577636414629404, 0.08751464815128336]
collision_forced: 0.088
clean_success_unforced: 0.07675438596491228
