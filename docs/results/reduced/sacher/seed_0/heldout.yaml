epoch: 60
seed: 1
episodes: 1000
success: 0.675
success_ci95: [0.6453485364754667, 0.703312098054589]
collision: 0.354
clean_success: 0.42
clean_success_ci95: [0.3897726821587803, 0.4508395991989084]
collision_forced: 0.088
clean_success_unforced: 0.4605263157894737
