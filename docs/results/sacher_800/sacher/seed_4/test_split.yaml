epoch: 800
seed: 20261224
episodes: 5000
success: 0.9858
success_ci95: [0.9821277080958729, 0.9887263926943096]
collision: 0.1188
clean_success: 0.8716
clean_success_ci95: [0.8620412356048395, 0.8805882083095942]
mean_return: -22.613050559392594
collision_forced: 0.0908
clean_success_unforced: 0.9586449626044875
