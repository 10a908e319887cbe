epoch: 150
seed: 1
episodes: 1000
success: 0.847
success_ci95: [0.823363445235336, 0.8679807843756888]
collision: 0.162
clean_success: 0.724
clean_success_ci95: [0.6954767082717307, 0.7508089039267406]
collision_forced: 0.088
clean_success_unforced: 0.793859649122807
