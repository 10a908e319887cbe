state: done
epoch: 60
epochs: 60
eval_success: 0.14
wall_time_s: 923.805883469
eta_s: 0
error: ""
