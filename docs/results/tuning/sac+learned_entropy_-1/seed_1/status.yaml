state: done
epoch: 60
epochs: 60
eval_success: 0.070000000000000007
wall_time_s: 1649.630127768
eta_s: 0
error: ""
