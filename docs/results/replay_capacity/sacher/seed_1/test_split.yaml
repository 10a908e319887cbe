epoch: 400
seed: 20261224
episodes: 5000
success: 0.924
success_ci95: [0.9163248647722884, 0.9310241239783035]
collision: 0.1158
clean_success: 0.815
clean_success_ci95: [0.8039967269290783, 0.8255196208455357]
mean_return: -25.30018142181409
collision_forced: 0.0908
clean_success_unforced: 0.896392432908051
