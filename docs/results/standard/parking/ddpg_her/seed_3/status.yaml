state: done
epoch: 40
epochs: 40
eval_success: 0.98
eval_return: -7.702856471985578
wall_time_s: 493.88372953
eta_s: 0
error: ""
