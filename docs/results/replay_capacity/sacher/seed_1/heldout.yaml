epoch: 400
seed: 1
episodes: 1000
success: 0.917
success_ci95: [0.8982635048659464, 0.9325449785571007]
collision: 0.117
clean_success: 0.804
clean_success_ci95: [0.7782523359291924, 0.8274209949115903]
collision_forced: 0.088
clean_success_unforced: 0.881578947368421
