epoch: 100
seed: 1
episodes: 1000
success: 0.995
success_ci95: [0.9883490446266249, 0.9978624644726756]
collision: 0.324
clean_success: 0.676
clean_success_ci95: [0.6463678032852955, 0.7042851777277892]
mean_return: -42.950404604557086
collision_forced: 0.094
clean_success_unforced: 0.7461368653421634
