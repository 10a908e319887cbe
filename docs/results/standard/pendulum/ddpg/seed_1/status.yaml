state: done
epoch: 20
epochs: 20
eval_success: 0
wall_time_s: 102.825252689
eta_s: 0
error: ""
