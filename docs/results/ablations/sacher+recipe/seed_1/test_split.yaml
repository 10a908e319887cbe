epoch: 150
seed: 20261224
episodes: 5000
success: 0.9162
success_ci95: [0.9081964487693074, 0.9235645161316272]
collision: 0.137
clean_success: 0.7936
clean_success_ci95: [0.7821585585959068, 0.8045906468219557]
mean_return: -29.04215396795565
collision_forced: 0.0908
clean_success_unforced: 0.8728552573691157
