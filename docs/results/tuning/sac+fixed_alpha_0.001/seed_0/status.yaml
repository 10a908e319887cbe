state: done
epoch: 60
epochs: 60
eval_success: 0.059999999999999998
wall_time_s: 1631.470901957
eta_s: 0
error: ""
