# A reduced Fig. 2: the same comparison (SACHER vs SAC vs DDPG, Table 1 networks, four seeds)
# on a budget a 2-core machine runs in under an hour: 12 trials of 30 epochs x 10 episodes
# (60k env steps each, 0.6 % of the paper's), 50 updates after each episode.
name: reduced
env:
  name: uav
algorithms:
  - name: sacher
  - name: sac
  - name: ddpg
seeds: [0, 1, 2, 3]
train:
  epochs: 30
  episodes_per_epoch: 10
  schedule: per_episode
  updates_per_episode: 50
  random_steps: 2000
  learning_starts: 2000
  checkpoint_every: 10
evaluation:
  episodes: 100
  final_fraction: 0.1
report:
  best_algorithm: sacher
  paths: 4
tracking:
  enabled: true
