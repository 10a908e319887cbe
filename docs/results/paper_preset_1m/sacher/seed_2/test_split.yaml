epoch: 120
seed: 20261224
episodes: 5000
success: 0.259
success_ci95: [0.24704537776491334, 0.27132465457260435]
collision: 0.2494
clean_success: 0.195
clean_success_ci95: [0.1842539469720059, 0.20621435121447904]
mean_return: -53.52324408607846
collision_forced: 0.0908
clean_success_unforced: 0.2144742630884294
