state: done
epoch: 100
epochs: 100
eval_success: 0.98
eval_return: -58.20873526269454
wall_time_s: 2452.622021519
eta_s: 0
error: ""
