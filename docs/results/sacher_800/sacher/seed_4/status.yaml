state: done
epoch: 800
epochs: 800
eval_success: 0.99
wall_time_s: 12179.494932413001
eta_s: 0
error: ""
