epoch: 150
seed: 20261224
episodes: 5000
success: 0.9084
success_ci95: [0.9000878237859453, 0.9160851172653321]
collision: 0.2228
clean_success: 0.7082
clean_success_ci95: [0.6954436064646651, 0.7206367224454132]
mean_return: -37.87509749179632
collision_forced: 0.0908
clean_success_unforced: 0.778926528816542
