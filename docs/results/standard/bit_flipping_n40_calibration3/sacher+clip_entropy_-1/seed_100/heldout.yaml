epoch: 80
seed: 1
episodes: 1000
success: 0.749
success_ci95: [0.7212080850643917, 0.7748861892098019]
collision: 0
clean_success: 0.749
clean_success_ci95: [0.7212080850643917, 0.7748861892098019]
mean_return: -10.866
