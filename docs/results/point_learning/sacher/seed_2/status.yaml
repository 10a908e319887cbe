state: done
epoch: 12
epochs: 12
eval_success: 0.98
wall_time_s: 4.828197886
eta_s: 0
error: ""
