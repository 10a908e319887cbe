epoch: 12
seed: 1
episodes: 1000
success: 0.941
success_ci95: [0.9246390972285408, 0.9539857017871995]
collision: 0
clean_success: 0.941
clean_success_ci95: [0.9246390972285408, 0.9539857017871995]
