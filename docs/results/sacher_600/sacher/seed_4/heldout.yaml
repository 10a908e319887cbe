epoch: 600
seed: 1
episodes: 1000
success: 0.985
success_ci95: [0.9753990230730932, 0.9908890211959184]
collision: 0.123
clean_success: 0.871
clean_success_ci95: [0.8487959904982232, 0.890364554705495]
collision_forced: 0.088
clean_success_unforced: 0.9550438596491229
