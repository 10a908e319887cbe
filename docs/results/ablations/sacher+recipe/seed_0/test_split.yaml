epoch: 150
seed: 20261224
episodes: 5000
success: 0.8948
success_ci95: [0.8859905654489446, 0.9030032570952384]
collision: 0.154
clean_success: 0.757
clean_success_ci95: [0.7449174800490159, 0.7686879211512248]
mean_return: -30.234694425932553
collision_forced: 0.0908
clean_success_unforced: 0.8326000879894413
