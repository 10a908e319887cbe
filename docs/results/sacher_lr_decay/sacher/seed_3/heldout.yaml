epoch: 400
seed: 1
episodes: 1000
success: 0.97
success_ci95: [0.9574965858524128, 0.9789062611711653]
collision: 0.131
clean_success: 0.853
clean_success_ci95: [0.8297022670609647, 0.8735960414482334]
collision_forced: 0.088
clean_success_unforced: 0.9353070175438597
