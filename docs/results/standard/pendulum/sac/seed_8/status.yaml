state: done
epoch: 20
epochs: 20
eval_success: 0
wall_time_s: 283.164455091
eta_s: 0
error: ""
