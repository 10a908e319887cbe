state: done
epoch: 400
epochs: 400
eval_success: 0.95
wall_time_s: 4621.000326041
eta_s: 0
error: ""
