state: done
epoch: 800
epochs: 800
eval_success: 0.98
wall_time_s: 12240.099311687
eta_s: 0
error: ""
