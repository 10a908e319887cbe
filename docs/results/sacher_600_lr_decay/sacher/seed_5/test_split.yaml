epoch: 600
seed: 20261224
episodes: 5000
success: 0.9896
success_ci95: [0.9863882308917424, 0.9920600353636577]
collision: 0.1182
clean_success: 0.8734
clean_success_ci95: [0.8638954850742665, 0.8823311951131648]
mean_return: -22.243603963428573
collision_forced: 0.0908
clean_success_unforced: 0.960624725032996
