epoch: 40
seed: 20261224
episodes: 5000
success: 0.8698
success_ci95: [0.8601875843129738, 0.8788446233284621]
collision: 0
clean_success: 0.8698
clean_success_ci95: [0.8601875843129738, 0.8788446233284621]
mean_return: -3.073
