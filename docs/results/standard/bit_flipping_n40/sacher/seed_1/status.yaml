state: done
epoch: 120
epochs: 120
eval_success: 0.94
eval_return: -2.66
wall_time_s: 7077.896546949
eta_s: 0
error: ""
