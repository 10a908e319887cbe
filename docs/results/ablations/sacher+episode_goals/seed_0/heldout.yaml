epoch: 150
seed: 1
episodes: 1000
success: 0.772
success_ci95: [0.7449850163320579, 0.7969332270518001]
collision: 0.149
clean_success: 0.656
clean_success_ci95: [0.6260105435553518, 0.684795507797155]
collision_forced: 0.088
clean_success_unforced: 0.7192982456140351
