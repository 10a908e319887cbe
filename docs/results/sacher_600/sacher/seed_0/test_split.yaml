epoch: 600
seed: 20261224
episodes: 5000
success: 0.9844
success_ci95: [0.9805744874896778, 0.9874817628659511]
collision: 0.1236
clean_success: 0.8646
clean_success_ci95: [0.85483585699303, 0.8738043347486345]
mean_return: -23.130989099191687
collision_forced: 0.0908
clean_success_unforced: 0.9509458864936208
