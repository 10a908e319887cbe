state: done
epoch: 150
epochs: 150
eval_success: 0.84
wall_time_s: 3061.898278869
eta_s: 0
error: ""
