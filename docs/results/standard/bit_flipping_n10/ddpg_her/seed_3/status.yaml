state: done
epoch: 40
epochs: 40
eval_success: 0.78
eval_return: -3.27
wall_time_s: 98.250523587
eta_s: 0
error: ""
