state: done
epoch: 10
epochs: 10
eval_success: 1
eval_return: 94.02045496551264
wall_time_s: 32.04067534
eta_s: 0
error: ""
