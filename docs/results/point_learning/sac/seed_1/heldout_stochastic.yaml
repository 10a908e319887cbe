epoch: 12
seed: 1
episodes: 1000
success: 0.058
success_ci95: [0.04513327823499824, 0.0742495762662325]
collision: 0
clean_success: 0.058
clean_success_ci95: [0.04513327823499824, 0.0742495762662325]
