state: done
epoch: 60
epochs: 60
eval_success: 0.96
eval_return: -1.1
wall_time_s: 445.838710737
eta_s: 0
error: ""
