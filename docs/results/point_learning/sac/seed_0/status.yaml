state: done
epoch: 12
epochs: 12
eval_success: 0
wall_time_s: 4.389021811
eta_s: 0
error: ""
