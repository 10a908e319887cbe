epoch: 600
seed: 20261224
episodes: 5000
success: 0.987
success_ci95: [0.9834654072308784, 0.9897868510746362]
collision: 0.1262
clean_success: 0.8652
clean_success_ci95: [0.8554531214333113, 0.8743861490660191]
mean_return: -22.82959310530572
collision_forced: 0.0908
clean_success_unforced: 0.9516058073031236
