state: done
epoch: 40
epochs: 40
eval_success: 0
eval_return: -20
wall_time_s: 552.408174621
eta_s: 0
error: ""
