# Learning study (docs/learning.md), round 3: levers aimed at clean success (arrival without
# any collision), one seed each, 150 epochs x 20 episodes (~400k env steps), compared with the
# recipe's seed 0 at the same env steps. Each starts from the recipe (goal_obstacle features,
# `future` goals, initial alpha 0.1, stored HER copies, one-step returns, Table 1 otherwise)
# and changes one lever.
name: study_clean_candidates
env:
  name: uav
  success_mode: arrival
algorithms:
  # the two nearest obstacles in the body frame instead of one
  - name: obstacles2
    preset: sacher
    agent: {input_features: goal_obstacles2, initial_alpha: 0.1}
    replay: {her_strategy: future}
  # stored HER copies with room for every env step of a 1M-step trial (5 rows per env step)
  - name: capacity5m
    preset: sacher
    agent: {input_features: goal_obstacle, initial_alpha: 0.1}
    replay: {her_strategy: future, capacity: 5000000}
seeds: [0]
train:
  epochs: 150
  episodes_per_epoch: 20
  schedule: per_episode
  updates_per_episode: 50
  random_steps: 5000
  learning_starts: 5000
  checkpoint_every: 5
evaluation:
  episodes: 100
  final_fraction: 0.1
report:
  best_algorithm: obstacles2
  paths: 4
tracking:
  enabled: false
