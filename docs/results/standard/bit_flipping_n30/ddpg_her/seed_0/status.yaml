state: done
epoch: 120
epochs: 120
eval_success: 0.09
eval_return: -27.88
wall_time_s: 2175.77491607
eta_s: 0
error: ""
