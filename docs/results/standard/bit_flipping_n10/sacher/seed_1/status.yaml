state: done
epoch: 40
epochs: 40
eval_success: 0.99
eval_return: -0.24
wall_time_s: 69.221655499
eta_s: 0
error: ""
