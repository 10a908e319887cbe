epoch: 40
seed: 1
episodes: 1000
success: 0.839
success_ci95: [0.8149299903062807, 0.860475467440513]
collision: 0
clean_success: 0.839
clean_success_ci95: [0.8149299903062807, 0.860475467440513]
