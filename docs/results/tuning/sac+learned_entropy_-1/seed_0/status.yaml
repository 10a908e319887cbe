state: done
epoch: 60
epochs: 60
eval_success: 0.070000000000000007
wall_time_s: 1642.582011187
eta_s: 0
error: ""
