state: done
epoch: 30
epochs: 30
eval_success: 1
eval_return: 93.30901406151243
wall_time_s: 373.977303365
eta_s: 0
error: ""
