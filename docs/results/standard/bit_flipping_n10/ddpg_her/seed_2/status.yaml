state: done
epoch: 40
epochs: 40
eval_success: 0.84
eval_return: -3.06
wall_time_s: 105.672971403
eta_s: 0
error: ""
