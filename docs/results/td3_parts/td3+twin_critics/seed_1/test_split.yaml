epoch: 60
seed: 20261224
episodes: 5000
success: 0.1102
success_ci95: [0.1018178158948974, 0.11918068454146917]
collision: 0.2616
clean_success: 0.076
clean_success_ci95: [0.06897587602169662, 0.08367513522771182]
mean_return: -67.63695939227972
collision_forced: 0.0908
clean_success_unforced: 0.08358996920369556
