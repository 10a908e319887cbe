# SACHER with the study's initial temperature 0.1 (docs/learning.md, round 4): the comparison's
# SACHER entry until four seeds of initial temperature 1 (sacher_alpha_1.yaml) ended above it on
# the fixed tasks' curve (docs/results.md, "SACHER's initial temperature"). Its four trials ran
# as the comparison's SACHER (experiments/comparison.yaml with initial_alpha 0.1); the
# leave-one-out ablations and the replay-capacity run are measured against them.
name: sacher_alpha_0_1
env:
  name: uav
  success_mode: arrival
algorithms:
  - name: sacher
    agent: {input_features: goal_obstacles2, initial_alpha: 0.1}
    replay: {her_strategy: future}
seeds: [0, 1, 2, 3]
train:
  epochs: 400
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
