state: done
epoch: 150
epochs: 150
eval_success: 0.78
wall_time_s: 1751.702141203
eta_s: 0
error: ""
