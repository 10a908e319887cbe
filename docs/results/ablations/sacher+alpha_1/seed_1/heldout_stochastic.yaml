epoch: 150
seed: 1
episodes: 1000
success: 0.924
success_ci95: [0.9059043568759517, 0.9388505519282977]
collision: 0.143
clean_success: 0.797
clean_success_ci95: [0.7709550842197117, 0.8207718212398687]
collision_forced: 0.088
clean_success_unforced: 0.8739035087719298
