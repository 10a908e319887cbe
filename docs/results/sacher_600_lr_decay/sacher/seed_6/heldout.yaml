epoch: 600
seed: 1
episodes: 1000
success: 0.985
success_ci95: [0.9753990230730932, 0.9908890211959184]
collision: 0.112
clean_success: 0.878
clean_success_ci95: [0.8562557152982502, 0.8968512552866701]
collision_forced: 0.088
clean_success_unforced: 0.9627192982456141
