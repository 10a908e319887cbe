state: done
epoch: 150
epochs: 150
eval_success: 0.72
wall_time_s: 2137.259327633
eta_s: 0
error: ""
