state: done
epoch: 150
epochs: 150
eval_success: 0.94
wall_time_s: 1795.850405898
eta_s: 0
error: ""
