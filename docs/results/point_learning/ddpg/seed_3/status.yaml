state: done
epoch: 12
epochs: 12
eval_success: 0.26
wall_time_s: 2.817288234
eta_s: 0
error: ""
