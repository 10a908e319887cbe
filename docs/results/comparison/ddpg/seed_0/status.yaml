state: done
epoch: 400
epochs: 400
eval_success: 0.46
wall_time_s: 7041.152768484
eta_s: 0
error: ""
