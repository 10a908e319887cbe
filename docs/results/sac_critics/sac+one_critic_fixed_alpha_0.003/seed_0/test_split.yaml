epoch: 60
seed: 20261224
episodes: 5000
success: 0.2302
success_ci95: [0.21874154426995504, 0.2420727076995978]
collision: 0.3158
clean_success: 0.1676
clean_success_ci95: [0.1575030151971859, 0.17820735305588814]
mean_return: -56.61558384818309
collision_forced: 0.0908
clean_success_unforced: 0.18433787945446548
