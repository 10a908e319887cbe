epoch: 120
seed: 1
episodes: 1000
success: 0.932
success_ci95: [0.9146861384770105, 0.9460075421914699]
collision: 0
clean_success: 0.932
clean_success_ci95: [0.9146861384770105, 0.9460075421914699]
mean_return: -3.196
