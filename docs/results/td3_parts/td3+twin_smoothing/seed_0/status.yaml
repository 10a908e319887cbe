state: done
epoch: 60
epochs: 60
eval_success: 0.1
wall_time_s: 715.52195118
eta_s: 0
error: ""
