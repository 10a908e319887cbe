epoch: 40
seed: 1
episodes: 1000
success: 0.01
success_ci95: [0.005440754445529249, 0.018309468870314774]
collision: 0
clean_success: 0.01
clean_success_ci95: [0.005440754445529249, 0.018309468870314774]
mean_return: -9.933
