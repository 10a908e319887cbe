state: done
epoch: 60
epochs: 60
eval_success: 0.72
wall_time_s: 1437.254435046
eta_s: 0
error: ""
