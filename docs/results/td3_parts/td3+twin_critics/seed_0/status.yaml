state: done
epoch: 60
epochs: 60
eval_success: 0.08
wall_time_s: 923.711588419
eta_s: 0
error: ""
