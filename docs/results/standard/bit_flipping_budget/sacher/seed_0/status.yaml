state: done
epoch: 60
epochs: 60
eval_success: 0.99
eval_return: -0.73
wall_time_s: 1208.559664184
eta_s: 0
error: ""
