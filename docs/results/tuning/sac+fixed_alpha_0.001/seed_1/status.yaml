state: done
epoch: 60
epochs: 60
eval_success: 0.14999999999999999
wall_time_s: 1623.281142388
eta_s: 0
error: ""
