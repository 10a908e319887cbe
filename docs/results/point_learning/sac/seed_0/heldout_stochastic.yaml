epoch: 12
seed: 1
episodes: 1000
success: 0.05
success_ci95: [0.03813026239274882, 0.06531382024425081]
collision: 0
clean_success: 0.05
clean_success_ci95: [0.03813026239274882, 0.06531382024425081]
