state: done
epoch: 150
epochs: 150
eval_success: 0.91
wall_time_s: 2198.344294287
eta_s: 0
error: ""
