epoch: 600
seed: 20261224
episodes: 5000
success: 0.9842
success_ci95: [0.9803531933480751, 0.9873033640883315]
collision: 0.1178
clean_success: 0.8724
clean_success_ci95: [0.8628652719921209, 0.8813629435992004]
mean_return: -22.679486361714453
collision_forced: 0.0908
clean_success_unforced: 0.959524857017158
