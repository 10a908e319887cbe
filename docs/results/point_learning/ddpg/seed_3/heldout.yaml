epoch: 12
seed: 1
episodes: 1000
success: 0.242
success_ci95: [0.2164742872986182, 0.26950032007992825]
collision: 0
clean_success: 0.242
clean_success_ci95: [0.2164742872986182, 0.26950032007992825]
