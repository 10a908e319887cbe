state: done
epoch: 400
epochs: 400
eval_success: 0.94
wall_time_s: 6370.183720962
eta_s: 0
error: ""
