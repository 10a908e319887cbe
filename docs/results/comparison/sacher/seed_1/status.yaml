state: done
epoch: 400
epochs: 400
eval_success: 0.91
wall_time_s: 4672.872658753
eta_s: 0
error: ""
