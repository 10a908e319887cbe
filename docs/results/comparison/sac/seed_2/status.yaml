state: done
epoch: 400
epochs: 400
eval_success: 0.29
wall_time_s: 10856.054341584
eta_s: 0
error: ""
