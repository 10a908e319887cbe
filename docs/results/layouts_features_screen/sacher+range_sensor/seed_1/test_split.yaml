epoch: 100
seed: 20261224
episodes: 5000
success: 0.9994
success_ci95: [0.9982372939514713, 0.9997959253458056]
collision: 0.3026
clean_success: 0.6974
clean_success_ci95: [0.6845192139259535, 0.709977697346138]
mean_return: -38.92710884577728
collision_forced: 0.0872
clean_success_unforced: 0.764022787028922
