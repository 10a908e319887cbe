epoch: 400
seed: 20261224
episodes: 5000
success: 0.4032
success_ci95: [0.38968249772794, 0.41686612936862316]
collision: 0.1466
clean_success: 0.354
clean_success_ci95: [0.34086166130073653, 0.3673625076672202]
mean_return: -28.728749120723073
collision_forced: 0.0908
clean_success_unforced: 0.3893532776066872
