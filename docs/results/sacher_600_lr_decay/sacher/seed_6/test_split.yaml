epoch: 600
seed: 20261224
episodes: 5000
success: 0.9852
success_ci95: [0.981461121348408, 0.9881939006841086]
collision: 0.1198
clean_success: 0.8706
clean_success_ci95: [0.86101135616465, 0.8796196231536739]
mean_return: -23.100935010137015
collision_forced: 0.0908
clean_success_unforced: 0.9575450945886493
