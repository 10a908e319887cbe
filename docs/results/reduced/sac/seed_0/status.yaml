state: done
epoch: 60
epochs: 60
eval_success: 0.05
wall_time_s: 862.857616106
eta_s: 0
error: ""
