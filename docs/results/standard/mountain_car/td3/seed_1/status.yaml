state: done
epoch: 30
epochs: 30
eval_success: 1
eval_return: 92.48645465862937
wall_time_s: 491.504567358
eta_s: 0
error: ""
