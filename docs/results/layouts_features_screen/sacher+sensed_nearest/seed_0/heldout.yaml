epoch: 100
seed: 1
episodes: 1000
success: 0.982
success_ci95: [0.9717267448294926, 0.9885842599904322]
collision: 0.404
clean_success: 0.586
clean_success_ci95: [0.5551996791811112, 0.6161421183593733]
mean_return: -59.58014709049149
collision_forced: 0.094
clean_success_unforced: 0.6467991169977925
