state: done
epoch: 120
epochs: 120
eval_success: 0.91
eval_return: -3.94
wall_time_s: 7139.467412805
eta_s: 0
error: ""
