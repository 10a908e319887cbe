state: done
epoch: 400
epochs: 400
eval_success: 0.23
wall_time_s: 5591.802976359
eta_s: 0
error: ""
