state: done
epoch: 120
epochs: 120
eval_success: 0.93
eval_return: -3.36
wall_time_s: 4693.541188829
eta_s: 0
error: ""
