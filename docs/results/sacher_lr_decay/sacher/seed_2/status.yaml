state: done
epoch: 400
epochs: 400
eval_success: 0.98
wall_time_s: 6559.258024765
eta_s: 0
error: ""
