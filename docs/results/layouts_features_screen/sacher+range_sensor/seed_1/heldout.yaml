epoch: 100
seed: 1
episodes: 1000
success: 1
success_ci95: [0.996173241514445, 1]
collision: 0.306
clean_success: 0.694
clean_success_ci95: [0.6647406510279685, 0.721774566679636]
mean_return: -40.89688539321698
collision_forced: 0.094
clean_success_unforced: 0.7660044150110376
