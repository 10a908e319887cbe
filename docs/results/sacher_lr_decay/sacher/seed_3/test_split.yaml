epoch: 400
seed: 20261224
episodes: 5000
success: 0.9694
success_ci95: [0.9642539648983366, 0.9738253165156439]
collision: 0.1316
clean_success: 0.8478
clean_success_ci95: [0.8375764960928126, 0.8574894904342057]
mean_return: -24.600494678909868
collision_forced: 0.0908
clean_success_unforced: 0.9324681038275406
