state: done
epoch: 60
epochs: 60
eval_success: 0.62
wall_time_s: 862.986593259
eta_s: 0
error: ""
