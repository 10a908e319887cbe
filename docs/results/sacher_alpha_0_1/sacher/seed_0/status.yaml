state: done
epoch: 400
epochs: 400
eval_success: 0.95999999999999996
wall_time_s: 8269.1049689419997
eta_s: 0
error: ""
