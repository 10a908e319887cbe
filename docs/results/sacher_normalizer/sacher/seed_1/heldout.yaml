epoch: 150
seed: 1
episodes: 1000
success: 0.892
success_ci95: [0.8712410199098767, 0.9097588014374481]
collision: 0.236
clean_success: 0.689
clean_success_ci95: [0.6596320732865386, 0.7169214120059215]
collision_forced: 0.088
clean_success_unforced: 0.7554824561403509
