epoch: 600
seed: 1
episodes: 1000
success: 0.994
success_ci95: [0.9869718317581478, 0.9972473308581237]
collision: 0.12
clean_success: 0.875
clean_success_ci95: [0.8530561617710384, 0.8940737693647953]
collision_forced: 0.088
clean_success_unforced: 0.9594298245614035
