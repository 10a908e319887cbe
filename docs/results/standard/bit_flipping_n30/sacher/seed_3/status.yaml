state: done
epoch: 120
epochs: 120
eval_success: 1
eval_return: -0.1
wall_time_s: 1776.204644716
eta_s: 0
error: ""
