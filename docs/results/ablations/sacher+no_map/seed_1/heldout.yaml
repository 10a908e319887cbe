epoch: 150
seed: 1
episodes: 1000
success: 0.718
success_ci95: [0.6893175585138386, 0.7450139747864594]
collision: 0.293
clean_success: 0.506
clean_success_ci95: [0.47504885836338107, 0.5369052205347923]
collision_forced: 0.088
clean_success_unforced: 0.5548245614035088
