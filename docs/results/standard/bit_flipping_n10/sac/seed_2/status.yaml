state: done
epoch: 40
epochs: 40
eval_success: 0.02
eval_return: -9.83
wall_time_s: 302.969362146
eta_s: 0
error: ""
