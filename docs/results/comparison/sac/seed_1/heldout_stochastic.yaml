epoch: 400
seed: 1
episodes: 1000
success: 0.195
success_ci95: [0.17163009389189862, 0.22070422878429005]
collision: 0.124
clean_success: 0.169
clean_success_ci95: [0.14704962548581355, 0.193483688631624]
collision_forced: 0.088
clean_success_unforced: 0.18530701754385964
