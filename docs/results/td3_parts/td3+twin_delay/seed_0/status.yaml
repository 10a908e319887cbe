state: done
epoch: 60
epochs: 60
eval_success: 0.06
wall_time_s: 572.908730801
eta_s: 0
error: ""
