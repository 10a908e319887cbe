epoch: 12
seed: 1
episodes: 1000
success: 0.969
success_ci95: [0.9563345039877078, 0.9780759965528414]
collision: 0
clean_success: 0.969
clean_success_ci95: [0.9563345039877078, 0.9780759965528414]
