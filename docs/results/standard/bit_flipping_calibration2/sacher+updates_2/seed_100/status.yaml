state: done
epoch: 60
epochs: 60
eval_success: 0.97
eval_return: -0.79
wall_time_s: 1033.32725489
eta_s: 0
error: ""
