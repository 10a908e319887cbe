epoch: 60
seed: 1
episodes: 1000
success: 0.14
success_ci95: [0.11986857462597704, 0.1628866914836227]
collision: 0.337
clean_success: 0.102
clean_success_ci95: [0.08473913518484719, 0.12230696456965467]
collision_forced: 0.088
clean_success_unforced: 0.1118421052631579
