epoch: 120
seed: 1
episodes: 1000
success: 0.29
success_ci95: [0.2627220349939292, 0.31888520357000394]
collision: 0.274
clean_success: 0.212
clean_success_ci95: [0.1877940523073313, 0.2384101605803485]
collision_forced: 0.088
clean_success_unforced: 0.2324561403508772
