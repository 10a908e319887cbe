state: done
epoch: 60
epochs: 60
eval_success: 0.15
wall_time_s: 1437.262728636
eta_s: 0
error: ""
