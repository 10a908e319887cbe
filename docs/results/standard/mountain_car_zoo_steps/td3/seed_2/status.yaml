state: done
epoch: 30
epochs: 30
eval_success: 1
eval_return: 93.89893739202526
wall_time_s: 2689.1967102
eta_s: 0
error: ""
