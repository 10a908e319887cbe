state: done
epoch: 20
epochs: 20
eval_success: 0
wall_time_s: 84.111693326
eta_s: 0
error: ""
