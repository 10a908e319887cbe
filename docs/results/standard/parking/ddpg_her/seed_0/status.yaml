state: done
epoch: 40
epochs: 40
eval_success: 1
eval_return: -7.9253705484420065
wall_time_s: 435.981926928
eta_s: 0
error: ""
