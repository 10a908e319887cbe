epoch: 150
seed: 1
episodes: 1000
success: 0.934
success_ci95: [0.9168907240940241, 0.9477876495405142]
collision: 0.145
clean_success: 0.81
clean_success_ci95: [0.7845166798033586, 0.8331107299355974]
collision_forced: 0.088
clean_success_unforced: 0.8881578947368421
