state: done
epoch: 12
epochs: 12
eval_success: 1
wall_time_s: 2.675074293
eta_s: 0
error: ""
