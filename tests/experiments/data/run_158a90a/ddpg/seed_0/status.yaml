state: done
epoch: 2
epochs: 2
eval_success: 0
wall_time_s: 0.037531372
eta_s: 0
error: ""
