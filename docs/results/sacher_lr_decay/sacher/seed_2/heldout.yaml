epoch: 400
seed: 1
episodes: 1000
success: 0.974
success_ci95: [0.9621761711573101, 0.9821960617983837]
collision: 0.131
clean_success: 0.848
clean_success_ci95: [0.8244190786570326, 0.868917497437021]
collision_forced: 0.088
clean_success_unforced: 0.9298245614035088
