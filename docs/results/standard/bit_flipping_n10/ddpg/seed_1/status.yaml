state: done
epoch: 40
epochs: 40
eval_success: 0.06
eval_return: -9.6
wall_time_s: 222.751830626
eta_s: 0
error: ""
