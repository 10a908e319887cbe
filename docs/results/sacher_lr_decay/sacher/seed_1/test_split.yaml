epoch: 400
seed: 20261224
episodes: 5000
success: 0.9728
success_ci95: [0.9679153866664605, 0.9769586743742935]
collision: 0.1274
clean_success: 0.8518
clean_success_ci95: [0.8416818186753238, 0.861378026236134]
mean_return: -24.782978375883864
collision_forced: 0.0908
clean_success_unforced: 0.9368675758908931
