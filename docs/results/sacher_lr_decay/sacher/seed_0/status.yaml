state: done
epoch: 400
epochs: 400
eval_success: 0.95
wall_time_s: 5778.83794592
eta_s: 0
error: ""
