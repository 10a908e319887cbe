state: done
epoch: 12
epochs: 12
eval_success: 0.01
wall_time_s: 4.404841623
eta_s: 0
error: ""
