state: done
epoch: 10
epochs: 10
eval_success: 1
eval_return: 94.25887846626665
wall_time_s: 22.844308521
eta_s: 0
error: ""
