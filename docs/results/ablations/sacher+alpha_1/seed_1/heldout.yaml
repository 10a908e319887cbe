epoch: 150
seed: 1
episodes: 1000
success: 0.926
success_ci95: [0.9080945943544141, 0.940645007415893]
collision: 0.136
clean_success: 0.801
clean_success_ci95: [0.7751234971811168, 0.824572794210579]
collision_forced: 0.088
clean_success_unforced: 0.8782894736842105
