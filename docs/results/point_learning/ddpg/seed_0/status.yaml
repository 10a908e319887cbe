state: done
epoch: 12
epochs: 12
eval_success: 0.44
wall_time_s: 2.762205219
eta_s: 0
error: ""
