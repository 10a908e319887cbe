epoch: 400
seed: 20261224
episodes: 5000
success: 0.9636
success_ci95: [0.9580427622068938, 0.9684454245496493]
collision: 0.1328
clean_success: 0.8414
clean_success_ci95: [0.8310129138427956, 0.8512628992691195]
mean_return: -25.298751341761836
collision_forced: 0.0908
clean_success_unforced: 0.9254289485261769
