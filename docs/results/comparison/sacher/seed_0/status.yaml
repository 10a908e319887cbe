state: done
epoch: 400
epochs: 400
eval_success: 0.96
wall_time_s: 4643.218676355
eta_s: 0
error: ""
