epoch: 600
seed: 1
episodes: 1000
success: 0.985
success_ci95: [0.9753990230730932, 0.9908890211959184]
collision: 0.117
clean_success: 0.872
clean_success_ci95: [0.8498604138497563, 0.8912924778369906]
collision_forced: 0.088
clean_success_unforced: 0.956140350877193
