state: done
epoch: 120
epochs: 120
eval_success: 0.27
wall_time_s: 2633.996464616
eta_s: 0
error: ""
