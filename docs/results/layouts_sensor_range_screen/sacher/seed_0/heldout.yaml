epoch: 100
seed: 1
episodes: 1000
success: 0.994
success_ci95: [0.9869718317581478, 0.9972473308581237]
collision: 0.312
clean_success: 0.682
clean_success_ci95: [0.6524865706462925, 0.7101204892649656]
mean_return: -39.28444778806169
collision_forced: 0.094
clean_success_unforced: 0.7527593818984547
