state: done
epoch: 12
epochs: 12
eval_success: 0.99
wall_time_s: 4.398171236
eta_s: 0
error: ""
