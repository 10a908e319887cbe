state: done
epoch: 400
epochs: 400
eval_success: 0.19
wall_time_s: 6841.425301177
eta_s: 0
error: ""
