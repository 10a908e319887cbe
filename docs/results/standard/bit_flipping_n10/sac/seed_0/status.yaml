state: done
epoch: 40
epochs: 40
eval_success: 0
eval_return: -10
wall_time_s: 364.002601071
eta_s: 0
error: ""
