state: done
epoch: 40
epochs: 40
eval_success: 0.01
eval_return: -9.91
wall_time_s: 225.880384609
eta_s: 0
error: ""
