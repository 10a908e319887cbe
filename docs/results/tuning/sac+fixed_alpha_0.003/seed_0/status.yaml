state: done
epoch: 60
epochs: 60
eval_success: 0.09
wall_time_s: 1484.200340376
eta_s: 0
error: ""
