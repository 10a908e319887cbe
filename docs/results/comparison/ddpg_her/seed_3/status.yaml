state: done
epoch: 400
epochs: 400
eval_success: 0.35
wall_time_s: 5595.644500084
eta_s: 0
error: ""
