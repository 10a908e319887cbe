epoch: 150
seed: 1
episodes: 1000
success: 0.935
success_ci95: [0.9179944906866292, 0.948676229430938]
collision: 0.147
clean_success: 0.814
clean_success_ci95: [0.7886979748203968, 0.8368988208506745]
collision_forced: 0.088
clean_success_unforced: 0.8925438596491229
