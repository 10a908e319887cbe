epoch: 800
seed: 20261224
episodes: 5000
success: 0.9916
success_ci95: [0.9886658498349266, 0.9937793456126935]
collision: 0.1134
clean_success: 0.8812
clean_success_ci95: [0.8719377523299077, 0.8898769517071807]
mean_return: -21.946331603603856
collision_forced: 0.0908
clean_success_unforced: 0.9692036955565332
