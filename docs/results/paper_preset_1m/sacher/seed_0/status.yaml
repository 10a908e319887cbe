state: done
epoch: 120
epochs: 120
eval_success: 0.19
wall_time_s: 2638.723765321
eta_s: 0
error: ""
