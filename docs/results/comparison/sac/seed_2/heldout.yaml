epoch: 400
seed: 1
episodes: 1000
success: 0.24
success_ci95: [0.21455652518754262, 0.2674333892249461]
collision: 0.124
clean_success: 0.207
clean_success_ci95: [0.18303292798076143, 0.23320955249177389]
collision_forced: 0.088
clean_success_unforced: 0.22697368421052633
