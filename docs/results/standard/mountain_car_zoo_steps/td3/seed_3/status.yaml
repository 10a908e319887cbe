state: done
epoch: 30
epochs: 30
eval_success: 1
eval_return: 93.75890631829807
wall_time_s: 2601.811793866
eta_s: 0
error: ""
