state: done
epoch: 400
epochs: 400
eval_success: 0.97
wall_time_s: 6487.681306199
eta_s: 0
error: ""
