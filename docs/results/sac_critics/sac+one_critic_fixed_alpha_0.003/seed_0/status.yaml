state: done
epoch: 60
epochs: 60
eval_success: 0.26
wall_time_s: 932.01618342
eta_s: 0
error: ""
