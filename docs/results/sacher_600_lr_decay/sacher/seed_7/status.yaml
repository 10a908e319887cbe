state: done
epoch: 600
epochs: 600
eval_success: 0.99
wall_time_s: 6909.782141419
eta_s: 0
error: ""
