epoch: 100
seed: 20261224
episodes: 5000
success: 0.9762
success_ci95: [0.9715953051318653, 0.9800735355356622]
collision: 0.4056
clean_success: 0.588
clean_success_ci95: [0.5742948116995162, 0.6015700727581536]
mean_return: -59.00535166752984
collision_forced: 0.0872
clean_success_unforced: 0.6441717791411042
