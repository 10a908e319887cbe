state: done
epoch: 60
epochs: 60
eval_success: 0.59
wall_time_s: 856.735449651
eta_s: 0
error: ""
