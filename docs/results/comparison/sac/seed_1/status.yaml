state: done
epoch: 400
epochs: 400
eval_success: 0.21
wall_time_s: 6803.98435938
eta_s: 0
error: ""
