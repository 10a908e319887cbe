state: done
epoch: 60
epochs: 60
eval_success: 0.46000000000000002
wall_time_s: 896.463079021
eta_s: 0
error: ""
