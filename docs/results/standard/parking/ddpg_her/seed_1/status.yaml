state: done
epoch: 40
epochs: 40
eval_success: 0.92
eval_return: -9.34176164291799
wall_time_s: 446.426157065
eta_s: 0
error: ""
