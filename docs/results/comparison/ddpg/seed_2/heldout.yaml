epoch: 400
seed: 1
episodes: 1000
success: 0.369
success_ci95: [0.33964716115877136, 0.399355449564444]
collision: 0.137
clean_success: 0.326
clean_success_ci95: [0.29766113143613737, 0.35567058051683587]
collision_forced: 0.088
clean_success_unforced: 0.3574561403508772
