epoch: 80
seed: 20261224
episodes: 5000
success: 0.7608
success_ci95: [0.7487782324127406, 0.7724213342527178]
collision: 0
clean_success: 0.7608
clean_success_ci95: [0.7487782324127406, 0.7724213342527178]
mean_return: -10.3628
