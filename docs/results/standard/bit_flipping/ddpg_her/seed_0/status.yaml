state: done
epoch: 40
epochs: 40
eval_success: 0.38
eval_return: -13.66
wall_time_s: 150.576111749
eta_s: 0
error: ""
