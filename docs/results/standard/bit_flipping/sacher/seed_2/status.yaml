state: done
epoch: 40
epochs: 40
eval_success: 0.89
eval_return: -2.56
wall_time_s: 189.39080811
eta_s: 0
error: ""
