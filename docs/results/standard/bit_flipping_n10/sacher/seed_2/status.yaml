state: done
epoch: 40
epochs: 40
eval_success: 1
eval_return: -0.22
wall_time_s: 70.30253645
eta_s: 0
error: ""
