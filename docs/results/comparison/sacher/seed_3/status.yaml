state: done
epoch: 400
epochs: 400
eval_success: 0.99
wall_time_s: 4642.813602536
eta_s: 0
error: ""
