epoch: 800
seed: 1
episodes: 1000
success: 0.987
success_ci95: [0.9778855576244203, 0.9923871796106489]
collision: 0.122
clean_success: 0.869
clean_success_ci95: [0.8466683584396694, 0.888507493797991]
collision_forced: 0.088
clean_success_unforced: 0.9528508771929824
