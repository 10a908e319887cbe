epoch: 400
seed: 20261224
episodes: 5000
success: 0.9832
success_ci95: [0.9792487778494415, 0.9864093149908554]
collision: 0.1274
clean_success: 0.8606
clean_success_ci95: [0.8507223319617899, 0.8699240013954349]
mean_return: -24.092605774298033
collision_forced: 0.0908
clean_success_unforced: 0.9465464144302683
