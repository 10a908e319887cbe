state: done
epoch: 40
epochs: 40
eval_success: 0.99
eval_return: -7.4554831152409315
wall_time_s: 572.078390744
eta_s: 0
error: ""
