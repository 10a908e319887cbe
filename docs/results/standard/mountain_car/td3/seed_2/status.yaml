state: done
epoch: 30
epochs: 30
eval_success: 1
eval_return: 89.66004560538568
wall_time_s: 409.107686583
eta_s: 0
error: ""
