state: done
epoch: 600
epochs: 600
eval_success: 0.98
wall_time_s: 7238.506449974
eta_s: 0
error: ""
