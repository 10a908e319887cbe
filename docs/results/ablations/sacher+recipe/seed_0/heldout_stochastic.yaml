epoch: 150
seed: 1
episodes: 1000
success: 0.879
success_ci95: [0.8573230993571588, 0.8977762177107904]
collision: 0.169
clean_success: 0.727
clean_success_ci95: [0.6985586005647291, 0.7537040510828288]
collision_forced: 0.088
clean_success_unforced: 0.7971491228070176
