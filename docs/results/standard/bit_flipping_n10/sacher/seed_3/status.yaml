state: done
epoch: 40
epochs: 40
eval_success: 0.98
eval_return: -0.42
wall_time_s: 83.125103093
eta_s: 0
error: ""
