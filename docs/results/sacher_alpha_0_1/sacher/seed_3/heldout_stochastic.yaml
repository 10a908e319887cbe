epoch: 400
seed: 1
episodes: 1000
success: 0.961
success_ci95: [0.9471306895804986, 0.9713410390958196]
collision: 0.137
clean_success: 0.838
clean_success_ci95: [0.8138772231121078, 0.8595358881516569]
collision_forced: 0.088
clean_success_unforced: 0.918859649122807
