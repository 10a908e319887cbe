state: done
epoch: 40
epochs: 40
eval_success: 0.48
eval_return: -12.19
wall_time_s: 173.923098973
eta_s: 0
error: ""
