epoch: 60
seed: 1
episodes: 1000
success: 0.638
success_ci95: [0.6077382275254601, 0.6672055871325266]
collision: 0.354
clean_success: 0.4
clean_success_ci95: [0.37007478121137727, 0.4306905704857338]
collision_forced: 0.088
clean_success_unforced: 0.43859649122807015
