# Learning study (docs/learning.md), round 4: the best round-3 configuration with four seeds to
# ~1M env steps (400 epochs x 20 episodes, as recipe_1m.yaml): the two nearest obstacles in the
# body frame (goal_obstacles2) and 100 gradient steps after each episode. The rest is the
# recipe: `future` goals, initial alpha 0.1, stored HER copies, one-step returns.
# Seeds 0 and 1 are clean_obstacles2_updates100.yaml's trials extended with
# `sacher run ... --resume --set train.epochs=400`; this file runs all four from scratch.
name: study_obstacles2_updates100_1m
env:
  name: uav
  success_mode: arrival
algorithms:
  - name: obstacles2_updates100
    preset: sacher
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
  best_algorithm: obstacles2_updates100
  paths: 4
tracking:
  enabled: false
