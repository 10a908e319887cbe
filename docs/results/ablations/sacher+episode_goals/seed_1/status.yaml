state: done
epoch: 150
epochs: 150
eval_success: 0.78
wall_time_s: 1753.459526167
eta_s: 0
error: ""
