epoch: 60
seed: 1
episodes: 1000
success: 0.143
success_ci95: [0.12266731749770252, 0.16606498806098383]
collision: 0.275
clean_success: 0.095
clean_success_ci95: [0.07834523457904741, 0.11475443979425223]
collision_forced: 0.088
clean_success_unforced: 0.10416666666666667
