state: done
epoch: 60
epochs: 60
eval_success: 0.17000000000000001
wall_time_s: 831.45550128299999
eta_s: 0
error: ""
