state: done
epoch: 2
epochs: 2
eval_success: 0
wall_time_s: 0.034281797000000003
eta_s: 0
error: ""
