state: done
epoch: 80
epochs: 80
eval_success: 0.82
eval_return: -8.02
wall_time_s: 3233.695778802
eta_s: 0
error: ""
