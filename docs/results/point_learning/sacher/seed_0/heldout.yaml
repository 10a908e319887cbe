epoch: 12
seed: 1
episodes: 1000
success: 0.988
success_ci95: [0.9791427315245017, 0.9931223521935965]
collision: 0
clean_success: 0.988
clean_success_ci95: [0.9791427315245017, 0.9931223521935965]
