state: done
epoch: 60
epochs: 60
eval_success: 0.99
eval_return: -0.38
wall_time_s: 772.550551499
eta_s: 0
error: ""
