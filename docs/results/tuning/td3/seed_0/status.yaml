state: done
epoch: 60
epochs: 60
eval_success: 0.040000000000000001
wall_time_s: 1161.571551821
eta_s: 0
error: ""
