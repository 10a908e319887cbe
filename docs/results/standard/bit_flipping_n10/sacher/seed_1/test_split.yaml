epoch: 40
seed: 20261224
episodes: 5000
success: 0.9914
success_ci95: [0.9884366781599928, 0.993608824368405]
collision: 0
clean_success: 0.9914
clean_success_ci95: [0.9884366781599928, 0.993608824368405]
mean_return: -0.2772
