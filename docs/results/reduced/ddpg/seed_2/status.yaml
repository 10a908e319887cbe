state: done
epoch: 60
epochs: 60
eval_success: 0.2
wall_time_s: 256.308785346
eta_s: 0
error: ""
