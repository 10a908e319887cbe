epoch: 400
seed: 1
episodes: 1000
success: 0.969
success_ci95: [0.9563345039877078, 0.9780759965528414]
collision: 0.136
clean_success: 0.844
clean_success_ci95: [0.8201985055513945, 0.8651686846105435]
collision_forced: 0.088
clean_success_unforced: 0.9254385964912281
