state: done
epoch: 60
epochs: 60
eval_success: 0.080000000000000002
wall_time_s: 1157.3506647480001
eta_s: 0
error: ""
