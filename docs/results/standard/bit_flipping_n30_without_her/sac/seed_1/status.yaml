state: done
epoch: 20
epochs: 20
eval_success: 0
eval_return: -30
wall_time_s: 539.233278149
eta_s: 0
error: ""
