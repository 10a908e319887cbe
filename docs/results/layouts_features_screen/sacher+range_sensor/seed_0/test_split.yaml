epoch: 100
seed: 20261224
episodes: 5000
success: 0.9864
success_ci95: [0.982795771379468, 0.9892574081683806]
collision: 0.2898
clean_success: 0.7062
clean_success_ci95: [0.6934199307234178, 0.7186634689944408]
mean_return: -40.74464563355832
collision_forced: 0.0872
clean_success_unforced: 0.7736634531113059
