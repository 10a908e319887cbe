state: done
epoch: 120
epochs: 120
eval_success: 0.12
eval_return: -26.85
wall_time_s: 2157.30738836
eta_s: 0
error: ""
