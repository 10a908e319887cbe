state: done
epoch: 600
epochs: 600
eval_success: 0.98
wall_time_s: 7470.210955784
eta_s: 0
error: ""
