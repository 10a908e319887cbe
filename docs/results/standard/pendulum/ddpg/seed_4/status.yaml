state: done
epoch: 20
epochs: 20
eval_success: 0
wall_time_s: 114.071536058
eta_s: 0
error: ""
