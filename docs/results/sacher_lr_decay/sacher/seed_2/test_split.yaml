epoch: 400
seed: 20261224
episodes: 5000
success: 0.9836
success_ci95: [0.979690142829181, 0.98676733584956]
collision: 0.1248
clean_success: 0.8608
clean_success_ci95: [0.8509279441829278, 0.870118082093519]
mean_return: -24.014604088662786
collision_forced: 0.0908
clean_success_unforced: 0.9467663880334359
