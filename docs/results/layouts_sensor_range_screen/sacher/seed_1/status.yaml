state: done
epoch: 100
epochs: 100
eval_success: 1
eval_return: -44.43127597877523
wall_time_s: 1396.506412649
eta_s: 0
error: ""
