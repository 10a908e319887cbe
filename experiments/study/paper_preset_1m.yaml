# Learning study (docs/learning.md): the paper's SACHER preset exactly as shipped (Table 1,
# `episode` goals, k = 4 stored copies, raw inputs, initial alpha 1, 50 updates per 200-step
# episode) past 1M env steps: 120 epochs x 50 episodes (arrivals end episodes early, so 100
# epochs are only ~0.9M steps), as the paper's epochs (evaluation every
# 10k env steps on the 100 fixed tasks).
name: study_paper_preset_1m
env:
  name: uav
  success_mode: arrival
algorithms:
  - name: sacher
seeds: [0]
train:
  epochs: 120
  episodes_per_epoch: 50
  schedule: per_episode
  updates_per_episode: 50
  random_steps: 10000
  learning_starts: 10000
  checkpoint_every: 5
evaluation:
  episodes: 100
  final_fraction: 0.1
report:
  best_algorithm: sacher
  paths: 4
tracking:
  enabled: false
