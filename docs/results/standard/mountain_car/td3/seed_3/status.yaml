state: done
epoch: 30
epochs: 30
eval_success: 1
eval_return: 92.4177760755878
wall_time_s: 1264.870064221
eta_s: 0
error: ""
