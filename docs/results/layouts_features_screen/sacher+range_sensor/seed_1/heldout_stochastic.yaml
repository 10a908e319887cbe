epoch: 100
seed: 1
episodes: 1000
success: 1
success_ci95: [0.996173241514445, 1]
collision: 0.316
clean_success: 0.684
clean_success_ci95: [0.6545273749814833, 0.7120643778958327]
mean_return: -42.89865221250907
collision_forced: 0.094
clean_success_unforced: 0.7549668874172185
