state: done
epoch: 60
epochs: 60
eval_success: 0.79
wall_time_s: 1438.53803337
eta_s: 0
error: ""
