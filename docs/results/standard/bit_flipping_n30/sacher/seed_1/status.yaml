state: done
epoch: 120
epochs: 120
eval_success: 0.99
eval_return: -0.39
wall_time_s: 1715.134077466
eta_s: 0
error: ""
