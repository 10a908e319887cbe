epoch: 600
seed: 20261224
episodes: 5000
success: 0.9888
success_ci95: [0.9854848874542347, 0.9913646071242775]
collision: 0.1216
clean_success: 0.8716
clean_success_ci95: [0.8620412356048395, 0.8805882083095942]
mean_return: -22.184881066210277
collision_forced: 0.0908
clean_success_unforced: 0.9586449626044875
