state: done
epoch: 12
epochs: 12
eval_success: 0.98
wall_time_s: 4.337248441
eta_s: 0
error: ""
