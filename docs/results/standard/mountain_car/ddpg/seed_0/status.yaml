state: done
epoch: 30
epochs: 30
eval_success: 1
eval_return: 94.06462099878118
wall_time_s: 579.26596408
eta_s: 0
error: ""
