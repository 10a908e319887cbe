state: done
epoch: 150
epochs: 150
eval_success: 0.74
wall_time_s: 2142.944195465
eta_s: 0
error: ""
