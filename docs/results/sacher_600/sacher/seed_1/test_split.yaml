epoch: 600
seed: 20261224
episodes: 5000
success: 0.9824
success_ci95: [0.978367570718901, 0.985691750444508]
collision: 0.1298
clean_success: 0.8564
clean_success_ci95: [0.846405994425846, 0.8658467876277174]
mean_return: -24.94323127822662
collision_forced: 0.0908
clean_success_unforced: 0.9419269687637484
