state: done
epoch: 12
epochs: 12
eval_success: 0.1
wall_time_s: 2.819988782
eta_s: 0
error: ""
