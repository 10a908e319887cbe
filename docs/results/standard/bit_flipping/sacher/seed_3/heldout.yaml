epoch: 40
seed: 1
episodes: 1000
success: 0.76
success_ci95: [0.7325666107750539, 0.7854434748124575]
collision: 0
clean_success: 0.76
clean_success_ci95: [0.7325666107750539, 0.7854434748124575]
