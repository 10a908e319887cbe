state: done
epoch: 150
epochs: 150
eval_success: 0.87
wall_time_s: 1121.326577251
eta_s: 0
error: ""
