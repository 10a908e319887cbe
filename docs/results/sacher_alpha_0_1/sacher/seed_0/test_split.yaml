epoch: 400
seed: 20261224
episodes: 5000
success: 0.9736
success_ci95: [0.9687794592279957, 0.9776933734896462]
collision: 0.1288
clean_success: 0.8514
clean_success_ci95: [0.8412711767678183, 0.8609892823051957]
mean_return: -25.304633936794044
collision_forced: 0.0908
clean_success_unforced: 0.9364276286845579
