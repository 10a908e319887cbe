epoch: 100
seed: 1
episodes: 1000
success: 0.997
success_ci95: [0.9912169859464969, 0.9989792161188614]
collision: 0.333
clean_success: 0.664
clean_success_ci95: [0.6341464130394475, 0.6925984101772905]
mean_return: -86.37337104317301
collision_forced: 0.094
clean_success_unforced: 0.7328918322295805
