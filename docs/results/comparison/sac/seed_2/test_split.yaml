epoch: 400
seed: 20261224
episodes: 5000
success: 0.245
success_ci95: [0.2332775430369258, 0.2571139849550534]
collision: 0.1228
clean_success: 0.2094
clean_success_ci95: [0.19834727549873102, 0.22089891287173627]
mean_return: -35.27581667630953
collision_forced: 0.0908
clean_success_unforced: 0.23031236251649803
