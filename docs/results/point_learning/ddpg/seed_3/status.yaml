state: done
epoch: 12
epochs: 12
eval_success: 0.26
wall_time_s: 2.725204051
eta_s: 0
error: ""
