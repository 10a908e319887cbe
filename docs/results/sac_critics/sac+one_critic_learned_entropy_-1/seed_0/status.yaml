state: done
epoch: 60
epochs: 60
eval_success: 0.22
wall_time_s: 475.390706731
eta_s: 0
error: ""
