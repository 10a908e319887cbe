state: done
epoch: 150
epochs: 150
eval_success: 0.88
wall_time_s: 2198.276043077
eta_s: 0
error: ""
