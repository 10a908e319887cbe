state: done
epoch: 12
epochs: 12
eval_success: 0.06
wall_time_s: 2.766247425
eta_s: 0
error: ""
