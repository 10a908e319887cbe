state: done
epoch: 60
epochs: 60
eval_success: 0.17000000000000001
wall_time_s: 901.30284129799998
eta_s: 0
error: ""
