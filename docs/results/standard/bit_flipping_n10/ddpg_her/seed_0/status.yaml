state: done
epoch: 40
epochs: 40
eval_success: 0.86
eval_return: -2.86
wall_time_s: 101.15905473
eta_s: 0
error: ""
