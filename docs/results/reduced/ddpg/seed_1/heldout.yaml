epoch: 60
seed: 1
episodes: 1000
success: 0.204
success_ci95: [0.1801790152622816, 0.23008642576116703]
collision: 0.349
clean_success: 0.151
clean_success_ci95: [0.13014612063122316, 0.17452495679169433]
collision_forced: 0.088
clean_success_unforced: 0.16557017543859648
