state: done
epoch: 40
epochs: 40
eval_success: 1
eval_return: -7.845260401889682
wall_time_s: 508.424960946
eta_s: 0
error: ""
