state: done
epoch: 150
epochs: 150
eval_success: 0.93
wall_time_s: 1126.467135662
eta_s: 0
error: ""
