state: done
epoch: 120
epochs: 120
eval_success: 0.97
eval_return: -1.54
wall_time_s: 4359.847903544
eta_s: 0
error: ""
