epoch: 60
seed: 1
episodes: 1000
success: 0.065
success_ci95: [0.051323770569062045, 0.0820055093133709]
collision: 0.256
clean_success: 0.042
clean_success_ci95: [0.031220885546165447, 0.056284425226603055]
collision_forced: 0.088
clean_success_unforced: 0.046052631578947366
