state: done
epoch: 12
epochs: 12
eval_success: 0
wall_time_s: 5.111555667
eta_s: 0
error: ""
