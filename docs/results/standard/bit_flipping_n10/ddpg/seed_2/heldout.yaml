epoch: 40
seed: 1
episodes: 1000
success: 0.011
success_ci95: [0.006153174098086638, 0.019589395700786275]
collision: 0
clean_success: 0.011
clean_success_ci95: [0.006153174098086638, 0.019589395700786275]
mean_return: -9.955
