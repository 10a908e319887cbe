state: done
epoch: 120
epochs: 120
eval_success: 1
eval_return: -0.19
wall_time_s: 4422.279191165
eta_s: 0
error: ""
