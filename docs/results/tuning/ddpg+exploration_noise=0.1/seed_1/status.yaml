state: done
epoch: 60
epochs: 60
eval_success: 0.26000000000000001
wall_time_s: 833.913873491
eta_s: 0
error: ""
