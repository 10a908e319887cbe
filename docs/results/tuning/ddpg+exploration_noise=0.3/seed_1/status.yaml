state: done
epoch: 60
epochs: 60
eval_success: 0.34000000000000002
wall_time_s: 1110.199369141
eta_s: 0
error: ""
