state: done
epoch: 60
epochs: 60
eval_success: 0.13
wall_time_s: 922.244103856
eta_s: 0
error: ""
