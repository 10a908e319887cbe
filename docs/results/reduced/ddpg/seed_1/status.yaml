state: done
epoch: 60
epochs: 60
eval_success: 0.28
wall_time_s: 1428.682519983
eta_s: 0
error: ""
