state: done
epoch: 600
epochs: 600
eval_success: 0.97
wall_time_s: 7248.24307602
eta_s: 0
error: ""
