epoch: 100
seed: 1
episodes: 1000
success: 0.985
success_ci95: [0.9753990230730932, 0.9908890211959184]
collision: 0.305
clean_success: 0.689
clean_success_ci95: [0.6596320732865386, 0.7169214120059215]
mean_return: -44.13474888688931
collision_forced: 0.094
clean_success_unforced: 0.760485651214128
