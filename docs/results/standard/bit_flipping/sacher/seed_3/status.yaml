state: done
epoch: 40
epochs: 40
eval_success: 0.81
eval_return: -4.23
wall_time_s: 185.427195875
eta_s: 0
error: ""
