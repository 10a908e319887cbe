state: done
epoch: 40
epochs: 40
eval_success: 1
eval_return: -0.11
wall_time_s: 65.237133245
eta_s: 0
error: ""
