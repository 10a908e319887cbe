epoch: 12
seed: 1
episodes: 1000
success: 0.935
success_ci95: [0.9179944906866292, 0.948676229430938]
collision: 0
clean_success: 0.935
clean_success_ci95: [0.9179944906866292, 0.948676229430938]
