epoch: 120
seed: 1
episodes: 1000
success: 0.968
success_ci95: [0.9551752619162314, 0.9772428921412891]
collision: 0
clean_success: 0.968
clean_success_ci95: [0.9551752619162314, 0.9772428921412891]
mean_return: -6.897
