state: done
epoch: 12
epochs: 12
eval_success: 0.99
wall_time_s: 4.518982051
eta_s: 0
error: ""
