epoch: 120
seed: 20261224
episodes: 5000
success: 0.223
success_ci95: [0.2116772425138498, 0.2347480643637119]
collision: 0.2532
clean_success: 0.1566
clean_success_ci95: [0.14679065311810566, 0.16693660457775958]
mean_return: -59.25860197589618
collision_forced: 0.0908
clean_success_unforced: 0.17223933128024638
