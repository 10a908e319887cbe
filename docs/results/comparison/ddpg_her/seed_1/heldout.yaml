epoch: 400
seed: 1
episodes: 1000
success: 0.303
success_ci95: [0.27531542432193984, 0.3321923185213688]
collision: 0.203
clean_success: 0.258
clean_success_ci95: [0.23184403439388107, 0.2860081167131276]
collision_forced: 0.088
clean_success_unforced: 0.28289473684210525
