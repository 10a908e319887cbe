state: done
epoch: 400
epochs: 400
eval_success: 0.34
wall_time_s: 10752.643837915999
eta_s: 0
error: ""
