state: done
epoch: 60
epochs: 60
eval_success: 0.96
eval_return: -1.03
wall_time_s: 1045.50818909
eta_s: 0
error: ""
