epoch: 100
seed: 1
episodes: 1000
success: 0.993
success_ci95: [0.9856216845342334, 0.9966051315990092]
collision: 0.324
clean_success: 0.675
clean_success_ci95: [0.6453485364754667, 0.703312098054589]
mean_return: -43.15789244211017
collision_forced: 0.094
clean_success_unforced: 0.7450331125827815
