state: done
epoch: 100
epochs: 100
eval_success: 0.99
eval_return: -43.672969643428225
wall_time_s: 1395.558861338
eta_s: 0
error: ""
