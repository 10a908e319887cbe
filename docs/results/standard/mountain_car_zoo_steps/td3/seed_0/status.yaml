state: done
epoch: 30
epochs: 30
eval_success: 1
eval_return: 94.06348810237833
wall_time_s: 2379.313404815
eta_s: 0
error: ""
