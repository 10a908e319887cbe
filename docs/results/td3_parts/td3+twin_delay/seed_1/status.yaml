state: done
epoch: 60
epochs: 60
eval_success: 0.12
wall_time_s: 577.986388655
eta_s: 0
error: ""
