state: done
epoch: 120
epochs: 120
eval_success: 0.19
eval_return: -24.85
wall_time_s: 1726.360802161
eta_s: 0
error: ""
