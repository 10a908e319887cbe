state: done
epoch: 10
epochs: 10
eval_success: 1
eval_return: 92.30514780342901
wall_time_s: 22.457695566
eta_s: 0
error: ""
