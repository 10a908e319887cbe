epoch: 120
seed: 1
episodes: 1000
success: 0
success_ci95: [2.168404344971009e-19, 0.0038267584855551234]
collision: 0
clean_success: 0
clean_success_ci95: [2.168404344971009e-19, 0.0038267584855551234]
mean_return: -40
