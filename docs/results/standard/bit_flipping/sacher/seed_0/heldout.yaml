epoch: 40
seed: 1
episodes: 1000
success: 0.867
success_ci95: [0.8445423199288764, 0.8866488393427261]
collision: 0
clean_success: 0.867
clean_success_ci95: [0.8445423199288764, 0.8866488393427261]
