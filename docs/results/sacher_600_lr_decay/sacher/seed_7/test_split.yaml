epoch: 600
seed: 20261224
episodes: 5000
success: 0.9774
success_ci95: [0.9728992185701278, 0.9811677796127317]
collision: 0.1154
clean_success: 0.8674
clean_success_ci95: [0.8577169616149534, 0.8765189309958186]
mean_return: -23.13812480166786
collision_forced: 0.0908
clean_success_unforced: 0.9540255169379674
