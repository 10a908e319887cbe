epoch: 400
seed: 20261224
episodes: 5000
success: 0.2038
success_ci95: [0.1928639129561306, 0.21519087367612133]
collision: 0.1208
clean_success: 0.175
clean_success_ci95: [0.1647186332663361, 0.18578037299795105]
mean_return: -34.772127214418596
collision_forced: 0.0908
clean_success_unforced: 0.1924769027716674
