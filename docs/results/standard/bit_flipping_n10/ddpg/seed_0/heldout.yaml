epoch: 40
seed: 1
episodes: 1000
success: 0.006
success_ci95: [0.0027526691418763745, 0.01302816824185209]
collision: 0
clean_success: 0.006
clean_success_ci95: [0.0027526691418763745, 0.01302816824185209]
mean_return: -9.948
