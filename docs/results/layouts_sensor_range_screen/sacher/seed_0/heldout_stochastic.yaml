epoch: 100
seed: 1
episodes: 1000
success: 0.991
success_ci95: [0.982984183834662, 0.9952579393325229]
collision: 0.31
clean_success: 0.683
clean_success_ci95: [0.6535068964204829, 0.7110925099738041]
mean_return: -39.23739023356722
collision_forced: 0.094
clean_success_unforced: 0.7538631346578366
