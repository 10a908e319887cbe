epoch: 60
seed: 1
episodes: 1000
success: 0.768
success_ci95: [0.7408422968503318, 0.7931065606014108]
collision: 0.38
clean_success: 0.482
clean_success_ci95: [0.4511584546689284, 0.5129793086365515]
collision_forced: 0.088
clean_success_unforced: 0.5285087719298246
