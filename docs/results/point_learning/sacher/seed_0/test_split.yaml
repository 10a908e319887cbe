epoch: 12
seed: 20261224
episodes: 5000
success: 0.9872
success_ci95: [0.983688986793039, 0.9899629644316974]
collision: 0
clean_success: 0.9872
clean_success_ci95: [0.983688986793039, 0.9899629644316974]
mean_return: -10.2132
