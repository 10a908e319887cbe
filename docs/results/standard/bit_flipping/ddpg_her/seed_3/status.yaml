state: done
epoch: 40
epochs: 40
eval_success: 0.36
eval_return: -13.82
wall_time_s: 169.860361797
eta_s: 0
error: ""
