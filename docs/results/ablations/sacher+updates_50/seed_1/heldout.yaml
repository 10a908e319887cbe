epoch: 150
seed: 1
episodes: 1000
success: 0.94
success_ci95: [0.9235289252086434, 0.953103527324068]
collision: 0.174
clean_success: 0.785
clean_success_ci95: [0.7584721839546134, 0.8093465637086203]
collision_forced: 0.088
clean_success_unforced: 0.8607456140350878
