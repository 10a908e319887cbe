state: done
epoch: 40
epochs: 40
eval_success: 0.01
eval_return: -9.96
wall_time_s: 242.215059576
eta_s: 0
error: ""
