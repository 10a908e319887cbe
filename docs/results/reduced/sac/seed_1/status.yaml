state: done
epoch: 60
epochs: 60
eval_success: 0.11
wall_time_s: 853.826177094
eta_s: 0
error: ""
