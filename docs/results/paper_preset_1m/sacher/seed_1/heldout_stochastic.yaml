epoch: 120
seed: 1
episodes: 1000
success: 0.292
success_ci95: [0.2646576946068598, 0.3209342369231311]
collision: 0.265
clean_success: 0.214
clean_success_ci95: [0.1897000852144518, 0.24048882063928573]
collision_forced: 0.088
clean_success_unforced: 0.23464912280701755
