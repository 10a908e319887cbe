state: done
epoch: 150
epochs: 150
eval_success: 0.95
wall_time_s: 1829.228978583
eta_s: 0
error: ""
