state: done
epoch: 120
epochs: 120
eval_success: 0.1
eval_return: -27.72
wall_time_s: 1736.87115856
eta_s: 0
error: ""
