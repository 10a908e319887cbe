epoch: 60
seed: 20261224
episodes: 5000
success: 0.9794
success_ci95: [0.9750792015143168, 0.9829847258607627]
collision: 0
clean_success: 0.9794
clean_success_ci95: [0.9750792015143168, 0.9829847258607627]
mean_return: -0.642
