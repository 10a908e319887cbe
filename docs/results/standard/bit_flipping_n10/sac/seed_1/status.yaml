state: done
epoch: 40
epochs: 40
eval_success: 0.01
eval_return: -9.98
wall_time_s: 338.287941889
eta_s: 0
error: ""
