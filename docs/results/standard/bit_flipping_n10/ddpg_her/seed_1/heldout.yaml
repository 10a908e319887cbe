epoch: 40
seed: 1
episodes: 1000
success: 0.873
success_ci95: [0.8509252474282143, 0.8922199907415616]
collision: 0
clean_success: 0.873
clean_success_ci95: [0.8509252474282143, 0.8922199907415616]
mean_return: -2.565
