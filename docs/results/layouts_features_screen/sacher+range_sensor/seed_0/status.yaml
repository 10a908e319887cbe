state: done
epoch: 100
epochs: 100
eval_success: 0.98
eval_return: -46.96548592144158
wall_time_s: 1945.508313351
eta_s: 0
error: ""
