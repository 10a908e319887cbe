epoch: 400
seed: 20261224
episodes: 5000
success: 0.974
success_ci95: [0.9692118917750088, 0.978060326781077]
collision: 0.1282
clean_success: 0.8548
clean_success_ci95: [0.8447624248907378, 0.8642928138090497]
mean_return: -24.88027477263777
collision_forced: 0.0908
clean_success_unforced: 0.9401671799384074
