epoch: 800
seed: 1
episodes: 1000
success: 0.992
success_ci95: [0.9842936654690199, 0.995940804181194]
collision: 0.121
clean_success: 0.875
clean_success_ci95: [0.8530561617710384, 0.8940737693647953]
collision_forced: 0.088
clean_success_unforced: 0.9594298245614035
