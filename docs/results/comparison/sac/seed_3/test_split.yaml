epoch: 400
seed: 20261224
episodes: 5000
success: 0.3902
success_ci95: [0.3767684826978989, 0.4038001046492357]
collision: 0.1266
clean_success: 0.3366
clean_success_ci95: [0.32363178304217854, 0.3498191019534662]
mean_return: -33.67329424998087
collision_forced: 0.0908
clean_success_unforced: 0.3702155741311043
