epoch: 120
seed: 1
episodes: 1000
success: 0.929
success_ci95: [0.9113863365698452, 0.9433303046495486]
collision: 0
clean_success: 0.929
clean_success_ci95: [0.9113863365698452, 0.9433303046495486]
mean_return: -3.282
