state: done
epoch: 40
epochs: 40
eval_success: 0.97
eval_return: -8.635254382267595
wall_time_s: 454.169081406
eta_s: 0
error: ""
