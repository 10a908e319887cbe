epoch: 120
seed: 1
episodes: 1000
success: 0.074
success_ci95: [0.05935499258410698, 0.09190540564558597]
collision: 0
clean_success: 0.074
clean_success_ci95: [0.05935499258410698, 0.09190540564558597]
mean_return: -28.356
