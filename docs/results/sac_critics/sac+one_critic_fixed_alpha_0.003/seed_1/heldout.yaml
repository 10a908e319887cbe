epoch: 60
seed: 1
episodes: 1000
success: 0.114
success_ci95: [0.09576165709721693, 0.13519260045363163]
collision: 0.312
clean_success: 0.079
clean_success_ci95: [0.06384721576082919, 0.09737491488400823]
collision_forced: 0.088
clean_success_unforced: 0.08662280701754387
