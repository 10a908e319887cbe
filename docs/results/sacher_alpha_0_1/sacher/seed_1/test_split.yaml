epoch: 400
seed: 20261224
episodes: 5000
success: 0.9658
success_ci95: [0.960394103115057, 0.9704907057529278]
collision: 0.1282
clean_success: 0.8442
clean_success_ci95: [0.8338837488942976, 0.8539877650867251]
mean_return: -24.87456678259701
collision_forced: 0.0908
clean_success_unforced: 0.9285085789705235
