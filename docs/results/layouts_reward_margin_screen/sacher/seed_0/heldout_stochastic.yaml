epoch: 100
seed: 1
episodes: 1000
success: 0.997
success_ci95: [0.9912169859464969, 0.9989792161188614]
collision: 0.334
clean_success: 0.663
clean_success_ci95: [0.6331289213315938, 0.6916235554021153]
mean_return: -86.86727363211946
collision_forced: 0.094
clean_success_unforced: 0.7317880794701986
