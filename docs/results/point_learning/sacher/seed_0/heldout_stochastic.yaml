epoch: 12
seed: 1
episodes: 1000
success: 0.961
success_ci95: [0.9471306895804986, 0.9713410390958196]
collision: 0
clean_success: 0.961
clean_success_ci95: [0.9471306895804986, 0.9713410390958196]
