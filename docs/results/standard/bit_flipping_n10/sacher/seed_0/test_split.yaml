epoch: 40
seed: 20261224
episodes: 5000
success: 0.9952
success_ci95: [0.9928674488725447, 0.9967722191210707]
collision: 0
clean_success: 0.9952
clean_success_ci95: [0.9928674488725447, 0.9967722191210707]
mean_return: -0.174
