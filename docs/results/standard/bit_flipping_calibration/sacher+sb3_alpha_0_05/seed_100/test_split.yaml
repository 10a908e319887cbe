epoch: 40
seed: 20261224
episodes: 5000
success: 0.633
success_ci95: [0.619542895384541, 0.6462528958980738]
collision: 0
clean_success: 0.633
clean_success_ci95: [0.619542895384541, 0.6462528958980738]
mean_return: -8.1818
