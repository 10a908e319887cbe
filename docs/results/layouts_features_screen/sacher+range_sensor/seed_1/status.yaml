state: done
epoch: 100
epochs: 100
eval_success: 1
eval_return: -44.17834319048678
wall_time_s: 1671.872207205
eta_s: 0
error: ""
