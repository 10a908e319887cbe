state: done
epoch: 60
epochs: 60
eval_success: 0.07
wall_time_s: 896.204059546
eta_s: 0
error: ""
