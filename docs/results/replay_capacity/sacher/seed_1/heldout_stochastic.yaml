epoch: 400
seed: 1
episodes: 1000
success: 0.921
success_ci95: [0.9026250851159918, 0.9361527842391708]
collision: 0.118
clean_success: 0.807
clean_success_ci95: [0.781383383844143, 0.8302669864457263]
collision_forced: 0.088
clean_success_unforced: 0.8848684210526315
