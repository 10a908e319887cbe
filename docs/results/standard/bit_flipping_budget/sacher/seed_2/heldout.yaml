epoch: 60
seed: 1
episodes: 1000
success: 0.987
success_ci95: [0.9778855576244203, 0.9923871796106489]
collision: 0
clean_success: 0.987
clean_success_ci95: [0.9778855576244203, 0.9923871796106489]
mean_return: -0.51
