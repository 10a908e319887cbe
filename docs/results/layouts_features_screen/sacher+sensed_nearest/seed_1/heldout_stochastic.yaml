epoch: 100
seed: 1
episodes: 1000
success: 0.999
success_ci95: [0.9943574414020421, 0.9998234536293739]
collision: 0.386
clean_success: 0.614
clean_success_ci95: [0.5834448620601524, 0.643682637005141]
mean_return: -54.27577992341621
collision_forced: 0.094
clean_success_unforced: 0.6777041942604857
