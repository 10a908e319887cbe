state: done
epoch: 30
epochs: 30
eval_success: 1
eval_return: 93.8681392760565
wall_time_s: 1930.063930309
eta_s: 0
error: ""
