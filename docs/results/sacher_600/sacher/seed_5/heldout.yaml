epoch: 600
seed: 1
episodes: 1000
success: 0.986
success_ci95: [0.9766379658824644, 0.9916424248695761]
collision: 0.133
clean_success: 0.857
clean_success_ci95: [0.8339350119390162, 0.8773326825022975]
collision_forced: 0.088
clean_success_unforced: 0.9396929824561403
