state: done
epoch: 30
epochs: 30
eval_success: 1
eval_return: 88.47134940912947
wall_time_s: 666.772723106
eta_s: 0
error: ""
