state: done
epoch: 150
epochs: 150
eval_success: 0.85
wall_time_s: 3058.6647891420002
eta_s: 0
error: ""
