state: done
epoch: 100
epochs: 100
eval_success: 1
eval_return: -108.0750118782185
wall_time_s: 2074.134283723
eta_s: 0
error: ""
