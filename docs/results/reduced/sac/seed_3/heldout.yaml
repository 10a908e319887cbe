epoch: 60
seed: 1
episodes: 1000
success: 0.095
success_ci95: [0.07834523457904741, 0.11475443979425223]
collision: 0.258
clean_success: 0.061
clean_success_ci95: [0.0477797751260337, 0.07758011882428367]
collision_forced: 0.088
clean_success_unforced: 0.0668859649122807
