epoch: 60
seed: 1
episodes: 1000
success: 0.629
success_ci95: [0.5986190226548378, 0.6583936736558891]
collision: 0.359
clean_success: 0.394
clean_success_ci95: [0.3641755734830001, 0.4246356993159376]
collision_forced: 0.088
clean_success_unforced: 0.43201754385964913
