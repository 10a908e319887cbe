state: done
epoch: 400
epochs: 400
eval_success: 0.89
wall_time_s: 6435.977475783
eta_s: 0
error: ""
