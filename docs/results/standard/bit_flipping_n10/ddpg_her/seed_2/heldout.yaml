epoch: 40
seed: 1
episodes: 1000
success: 0.857
success_ci95: [0.8339350119390162, 0.8773326825022975]
collision: 0
clean_success: 0.857
clean_success_ci95: [0.8339350119390162, 0.8773326825022975]
mean_return: -2.8
