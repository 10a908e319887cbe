state: done
epoch: 800
epochs: 800
eval_success: 0.99
wall_time_s: 12583.321508088
eta_s: 0
error: ""
