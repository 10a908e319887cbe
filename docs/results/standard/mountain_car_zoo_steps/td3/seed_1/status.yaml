state: done
epoch: 30
epochs: 30
eval_success: 1
eval_return: 94.01201658179393
wall_time_s: 2371.520401986
eta_s: 0
error: ""
