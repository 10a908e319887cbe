epoch: 30
seed: 1
episodes: 200
success: 0
success_ci95: [0, 0.018845326377266575]
collision: 0
clean_success: 0
clean_success_ci95: [0, 0.018845326377266575]
mean_return: -99.900001488626
