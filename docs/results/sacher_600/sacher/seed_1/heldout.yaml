epoch: 600
seed: 1
episodes: 1000
success: 0.978
success_ci95: [0.9669143266526004, 0.985427292235209]
collision: 0.14
clean_success: 0.847
clean_success_ci95: [0.823363445235336, 0.8679807843756888]
collision_forced: 0.088
clean_success_unforced: 0.9287280701754386
