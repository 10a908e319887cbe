epoch: 60
seed: 1
episodes: 1000
success: 0.117
success_ci95: [0.09852838761922869, 0.13840290938070654]
collision: 0.259
clean_success: 0.083
clean_success_ci95: [0.06745502144289929, 0.10173649513405368]
collision_forced: 0.088
clean_success_unforced: 0.09100877192982457
