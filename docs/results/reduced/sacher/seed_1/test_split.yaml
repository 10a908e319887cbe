epoch: 60
seed: 20261224
episodes: 5000
success: 0.787
success_ci95: [0.7754333401677951, 0.7981259989157423]
collision: 0.3906
clean_success: 0.484
clean_success_ci95: [0.4701656552862344, 0.4978589111760075]
mean_return: -62.21042738887543
collision_forced: 0.0908
clean_success_unforced: 0.5323361196656401
