state: done
epoch: 60
epochs: 60
eval_success: 0.18
wall_time_s: 478.013764943
eta_s: 0
error: ""
