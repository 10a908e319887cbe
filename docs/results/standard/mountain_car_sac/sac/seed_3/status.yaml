state: done
epoch: 10
epochs: 10
eval_success: 1
eval_return: 93.55848288275301
wall_time_s: 30.33178093
eta_s: 0
error: ""
