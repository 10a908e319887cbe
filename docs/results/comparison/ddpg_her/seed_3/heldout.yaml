epoch: 400
seed: 1
episodes: 1000
success: 0.308
success_ci95: [0.28016622636313016, 0.33730324889532304]
collision: 0.214
clean_success: 0.263
clean_success_ci95: [0.23665685979107837, 0.2911570237310747]
collision_forced: 0.088
clean_success_unforced: 0.2883771929824561
