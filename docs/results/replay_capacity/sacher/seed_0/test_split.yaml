epoch: 400
seed: 20261224
episodes: 5000
success: 0.9496
success_ci95: [0.9431834964737694, 0.9553261859372354]
collision: 0.1142
clean_success: 0.841
clean_success_ci95: [0.8306028858921046, 0.8508735413813664]
mean_return: -24.31824309443042
collision_forced: 0.0908
clean_success_unforced: 0.9249890013198416
