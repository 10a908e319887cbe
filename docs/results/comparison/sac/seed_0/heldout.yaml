epoch: 400
seed: 1
episodes: 1000
success: 0.205
success_ci95: [0.18113008647590154, 0.23112770103057598]
collision: 0.123
clean_success: 0.18
clean_success_ci95: [0.15742689252874323, 0.20502223290201207]
collision_forced: 0.088
clean_success_unforced: 0.19736842105263158
