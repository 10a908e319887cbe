state: done
epoch: 40
epochs: 40
eval_success: 0.75
eval_return: -5.42
wall_time_s: 556.704224076
eta_s: 0
error: ""
