state: done
epoch: 40
epochs: 40
eval_success: 0.38
eval_return: -13.71
wall_time_s: 145.900951287
eta_s: 0
error: ""
