epoch: 400
seed: 1
episodes: 1000
success: 0.969
success_ci95: [0.9563345039877078, 0.9780759965528414]
collision: 0.128
clean_success: 0.848
clean_success_ci95: [0.8244190786570326, 0.868917497437021]
collision_forced: 0.088
clean_success_unforced: 0.9298245614035088
