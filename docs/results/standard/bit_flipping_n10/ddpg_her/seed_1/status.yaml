state: done
epoch: 40
epochs: 40
eval_success: 0.82
eval_return: -3
wall_time_s: 101.717674438
eta_s: 0
error: ""
