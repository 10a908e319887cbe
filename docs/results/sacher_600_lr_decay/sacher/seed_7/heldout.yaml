epoch: 600
seed: 1
episodes: 1000
success: 0.975
success_ci95: [0.9633547107321566, 0.9830098687065659]
collision: 0.121
clean_success: 0.863
clean_success_ci95: [0.8402949039724817, 0.8829268693670053]
collision_forced: 0.088
clean_success_unforced: 0.9462719298245614
