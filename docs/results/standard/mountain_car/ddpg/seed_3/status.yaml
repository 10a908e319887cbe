state: done
epoch: 30
epochs: 30
eval_success: 1
eval_return: 91.93751254678436
wall_time_s: 333.484068779
eta_s: 0
error: ""
