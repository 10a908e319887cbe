epoch: 400
seed: 20261224
episodes: 5000
success: 0.9778
success_ci95: [0.9733345120945426, 0.9815318719267608]
collision: 0.1228
clean_success: 0.8618
clean_success_ci95: [0.8519561055299499, 0.8710883853426069]
mean_return: -23.36943930121154
collision_forced: 0.0908
clean_success_unforced: 0.9478662560492741
