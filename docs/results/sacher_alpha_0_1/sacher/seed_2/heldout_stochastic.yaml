epoch: 400
seed: 1
episodes: 1000
success: 0.968
success_ci95: [0.9551752619162314, 0.9772428921412891]
collision: 0.136
clean_success: 0.846
clean_success_ci95: [0.8223081403024968, 0.8670437428254991]
collision_forced: 0.088
clean_success_unforced: 0.9276315789473685
