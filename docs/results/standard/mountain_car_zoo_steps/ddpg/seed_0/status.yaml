state: done
epoch: 30
epochs: 30
eval_success: 1
eval_return: 94.06457005345437
wall_time_s: 2276.40265275
eta_s: 0
error: ""
