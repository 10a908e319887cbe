epoch: 600
seed: 1
episodes: 1000
success: 0.994
success_ci95: [0.9869718317581478, 0.9972473308581237]
collision: 0.122
clean_success: 0.874
clean_success_ci95: [0.8519904953398139, 0.8931470893129909]
collision_forced: 0.088
clean_success_unforced: 0.9583333333333334
