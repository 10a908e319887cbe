epoch: 400
seed: 1
episodes: 1000
success: 0.386
success_ci95: [0.35631736299485905, 0.41655513793984755]
collision: 0.126
clean_success: 0.331
clean_success_ci95: [0.3025295138380275, 0.36076393053009015]
collision_forced: 0.088
clean_success_unforced: 0.36293859649122806
