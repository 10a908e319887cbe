state: done
epoch: 100
epochs: 100
eval_success: 1
eval_return: -49.83699356465484
wall_time_s: 2536.548510817
eta_s: 0
error: ""
