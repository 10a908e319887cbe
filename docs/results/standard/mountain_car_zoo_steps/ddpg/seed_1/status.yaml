state: done
epoch: 30
epochs: 30
eval_success: 1
eval_return: 93.83803079072132
wall_time_s: 2274.064752888
eta_s: 0
error: ""
