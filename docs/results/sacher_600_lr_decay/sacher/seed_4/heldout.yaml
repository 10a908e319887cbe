epoch: 600
seed: 1
episodes: 1000
success: 0.987
success_ci95: [0.9778855576244203, 0.9923871796106489]
collision: 0.112
clean_success: 0.879
clean_success_ci95: [0.8573230993571588, 0.8977762177107904]
collision_forced: 0.088
clean_success_unforced: 0.9638157894736842
