state: done
epoch: 800
epochs: 800
eval_success: 1
wall_time_s: 12597.584405389
eta_s: 0
error: ""
