state: done
epoch: 40
epochs: 40
eval_success: 0.87
eval_return: -2.99
wall_time_s: 399.486653359
eta_s: 0
error: ""
