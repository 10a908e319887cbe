epoch: 12
seed: 20261224
episodes: 5000
success: 0.9836
success_ci95: [0.979690142829181, 0.98676733584956]
collision: 0
clean_success: 0.9836
clean_success_ci95: [0.979690142829181, 0.98676733584956]
mean_return: -10.279
