state: done
epoch: 30
epochs: 30
eval_success: 0
eval_return: -99.900001488626
wall_time_s: 1926.634849971
eta_s: 0
error: ""
