state: done
epoch: 40
epochs: 40
eval_success: 0.01
eval_return: -9.99
wall_time_s: 239.57389972
eta_s: 0
error: ""
