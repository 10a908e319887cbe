state: done
epoch: 40
epochs: 40
eval_success: 1
eval_return: -7.5225775215029715
wall_time_s: 622.104313289
eta_s: 0
error: ""
