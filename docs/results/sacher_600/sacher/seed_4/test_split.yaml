epoch: 600
seed: 20261224
episodes: 5000
success: 0.985
success_ci95: [0.9812392386801383, 0.9880160904331563]
collision: 0.1162
clean_success: 0.8742
clean_success_ci95: [0.8647197907932355, 0.8831056610710838]
mean_return: -23.02600135179568
collision_forced: 0.0908
clean_success_unforced: 0.9615046194456666
