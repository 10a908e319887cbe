# Learning study (docs/learning.md), round 3: the two levers that helped clean success, together:
# the two nearest obstacles in the body frame (goal_obstacles2, fewer collisions) and 100
# gradient steps after each episode (faster learning). One seed, 90 epochs x 20 episodes
# (~250k env steps), compared with clean_updates100.yaml's seed 0 at the same env steps. The
# rest is the recipe: `future` goals, initial alpha 0.1, stored HER copies, one-step returns.
name: study_clean_obstacles2_updates100
env:
  name: uav
  success_mode: arrival
algorithms:
  - name: obstacles2_updates100
    preset: sacher
    agent: {input_features: goal_obstacles2, initial_alpha: 0.1}
    replay: {her_strategy: future}
seeds: [0]
train:
  epochs: 90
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
