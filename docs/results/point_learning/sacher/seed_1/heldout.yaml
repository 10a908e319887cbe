epoch: 12
seed: 1
episodes: 1000
success: 0.98
success_ci95: [0.9693099947702822, 0.987016317083585]
collision: 0
clean_success: 0.98
clean_success_ci95: [0.9693099947702822, 0.987016317083585]
