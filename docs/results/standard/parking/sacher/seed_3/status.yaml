state: done
epoch: 40
epochs: 40
eval_success: 1
eval_return: -7.602674654275179
wall_time_s: 654.90583726
eta_s: 0
error: ""
