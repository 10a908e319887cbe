state: done
epoch: 60
epochs: 60
eval_success: 0.13
wall_time_s: 259.602812682
eta_s: 0
error: ""
