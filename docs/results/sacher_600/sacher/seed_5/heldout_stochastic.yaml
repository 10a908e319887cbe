epoch: 600
seed: 1
episodes: 1000
success: 0.986
success_ci95: [0.9766379658824644, 0.9916424248695761]
collision: 0.132
clean_success: 0.859
clean_success_ci95: [0.8360535141123197, 0.8791988732950519]
collision_forced: 0.088
clean_success_unforced: 0.9418859649122807
