state: done
epoch: 120
epochs: 120
eval_success: 0.21
wall_time_s: 2623.589654948
eta_s: 0
error: ""
