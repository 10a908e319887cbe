epoch: 60
seed: 1
episodes: 1000
success: 0.213
success_ci95: [0.18874695684098677, 0.2394496025297219]
collision: 0.324
clean_success: 0.142
clean_success_ci95: [0.12173404205455421, 0.16500591702110326]
collision_forced: 0.088
clean_success_unforced: 0.15570175438596492
