state: done
epoch: 120
epochs: 120
eval_success: 1
eval_return: -0.2
wall_time_s: 1637.476446701
eta_s: 0
error: ""
