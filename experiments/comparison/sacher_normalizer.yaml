# A screen of one lever that keeps the paper's method (docs/learning.md: a representation
# detail): the comparison's SACHER (initial temperature 1) with the running input normaliser
# (agent.normalize_observations: inputs scaled by their running mean and standard deviation,
# clipped at 5), 2 seeds x 150 epochs x 20 episodes, the ablations' budget. Its reference is
# the ablations' alpha_1 variant (experiments/comparison/ablations.yaml), the same setting
# without the normaliser on the same seeds and budget:
#   scripts/results.py paired ablations:sacher+alpha_1 sacher_normalizer
name: sacher_normalizer
env:
  name: uav
  success_mode: arrival
algorithms:
  - name: sacher
    agent: {input_features: goal_obstacles2, initial_alpha: 1, normalize_observations: true}
    replay: {her_strategy: future}
seeds: [0, 1]
train:
  epochs: 150
  episodes_per_epoch: 20
  schedule: per_episode
  updates_per_episode: 100
  random_steps: 5000
  learning_starts: 5000
  checkpoint_every: 5
evaluation:
  episodes: 100
  final_fraction: 0.1
report:
  best_algorithm: sacher
  paths: 4
tracking:
  enabled: false
