state: done
epoch: 400
epochs: 400
eval_success: 0.95
wall_time_s: 5829.278169839
eta_s: 0
error: ""
