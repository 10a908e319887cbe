state: done
epoch: 12
epochs: 12
eval_success: 0.04
wall_time_s: 4.339513954
eta_s: 0
error: ""
