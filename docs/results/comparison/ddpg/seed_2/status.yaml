state: done
epoch: 400
epochs: 400
eval_success: 0.41
wall_time_s: 4855.541205789999
eta_s: 0
error: ""
