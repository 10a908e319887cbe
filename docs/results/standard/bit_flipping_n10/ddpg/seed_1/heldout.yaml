epoch: 40
seed: 1
episodes: 1000
success: 0.009
success_ci95: [0.0047420606674770625, 0.01701581616533807]
collision: 0
clean_success: 0.009
clean_success_ci95: [0.0047420606674770625, 0.01701581616533807]
mean_return: -9.951
