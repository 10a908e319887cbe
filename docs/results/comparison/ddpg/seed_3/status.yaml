state: done
epoch: 400
epochs: 400
eval_success: 0.31
wall_time_s: 4768.871204585
eta_s: 0
error: ""
