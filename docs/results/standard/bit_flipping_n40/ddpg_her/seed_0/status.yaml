state: done
epoch: 120
epochs: 120
eval_success: 0
eval_return: -40
wall_time_s: 3390.666348422
eta_s: 0
error: ""
