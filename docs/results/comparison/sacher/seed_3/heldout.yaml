epoch: 400
seed: 1
episodes: 1000
success: 0.979
success_ci95: [0.9681097049387625, 0.9862242604320758]
collision: 0.132
clean_success: 0.851
clean_success_ci95: [0.8275879764800763, 0.871725639063064]
collision_forced: 0.088
clean_success_unforced: 0.9331140350877193
