state: done
epoch: 60
epochs: 60
eval_success: 0.050000000000000003
wall_time_s: 1774.6667827900001
eta_s: 0
error: ""
