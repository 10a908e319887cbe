state: done
epoch: 60
epochs: 60
eval_success: 0.17999999999999999
wall_time_s: 1122.089801029
eta_s: 0
error: ""
