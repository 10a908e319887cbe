epoch: 40
seed: 1
episodes: 1000
success: 0.899
success_ci95: [0.8787702573809262, 0.9161759893476009]
collision: 0
clean_success: 0.899
clean_success_ci95: [0.8787702573809262, 0.9161759893476009]
