state: done
epoch: 40
epochs: 40
eval_success: 0.63
eval_return: -8.22
wall_time_s: 373.887580284
eta_s: 0
error: ""
