state: done
epoch: 60
epochs: 60
eval_success: 0.97
eval_return: -0.98
wall_time_s: 688.692641787
eta_s: 0
error: ""
