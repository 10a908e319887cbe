state: done
epoch: 100
epochs: 100
eval_success: 1
eval_return: -98.07860872905817
wall_time_s: 2068.451744304
eta_s: 0
error: ""
