epoch: 60
seed: 1
episodes: 1000
success: 0.094
success_ci95: [0.07743417357376373, 0.11367315431650704]
collision: 0.256
clean_success: 0.06
clean_success_ci95: [0.04689647267593196, 0.07647107479135655]
collision_forced: 0.088
clean_success_unforced: 0.06578947368421052
