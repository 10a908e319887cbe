epoch: 120
seed: 1
episodes: 1000
success: 0.71
success_ci95: [0.681114796429996, 0.7372779650060708]
collision: 0
clean_success: 0.71
clean_success_ci95: [0.681114796429996, 0.7372779650060708]
mean_return: -21.664
