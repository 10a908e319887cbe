epoch: 12
seed: 20261224
episodes: 5000
success: 0.983
success_ci95: [0.9790282889823105, 0.9862301109387643]
collision: 0
clean_success: 0.983
clean_success_ci95: [0.9790282889823105, 0.9862301109387643]
mean_return: -10.3612
