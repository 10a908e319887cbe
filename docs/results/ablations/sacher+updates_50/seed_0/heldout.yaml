epoch: 150
seed: 1
episodes: 1000
success: 0.843
success_ci95: [0.8191441706597944, 0.8642306730191147]
collision: 0.164
clean_success: 0.72
clean_success_ci95: [0.6913699270789491, 0.7469462991874067]
collision_forced: 0.088
clean_success_unforced: 0.7894736842105263
