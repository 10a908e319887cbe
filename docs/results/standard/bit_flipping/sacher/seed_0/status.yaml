state: done
epoch: 40
epochs: 40
eval_success: 0.88
eval_return: -2.96
wall_time_s: 417.985823723
eta_s: 0
error: ""
