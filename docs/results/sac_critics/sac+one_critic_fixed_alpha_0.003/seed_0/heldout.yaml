epoch: 60
seed: 1
episodes: 1000
success: 0.214
success_ci95: [0.1897000852144518, 0.24048882063928573]
collision: 0.333
clean_success: 0.145
clean_success_ci95: [0.12453493622851891, 0.16818206229622523]
collision_forced: 0.088
clean_success_unforced: 0.15899122807017543
