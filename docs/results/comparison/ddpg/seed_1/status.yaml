state: done
epoch: 400
epochs: 400
eval_success: 0.45
wall_time_s: 6991.403403697
eta_s: 0
error: ""
