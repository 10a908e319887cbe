epoch: 600
seed: 20261224
episodes: 5000
success: 0.9886
success_ci95: [0.9852596468748426, 0.9911901547844478]
collision: 0.1206
clean_success: 0.8712
clean_success_ci95: [0.861629261777443, 0.8802007962985465]
mean_return: -22.76552862062403
collision_forced: 0.0908
clean_success_unforced: 0.9582050153981522
