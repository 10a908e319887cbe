epoch: 400
seed: 1
episodes: 1000
success: 0.968
success_ci95: [0.9551752619162314, 0.9772428921412891]
collision: 0.129
clean_success: 0.85
clean_success_ci95: [0.8265313415731996, 0.8707899274869118]
collision_forced: 0.088
clean_success_unforced: 0.9320175438596491
