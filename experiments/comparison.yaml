# The comparison (docs/results.md): each algorithm with the recipe's shared levers (the two
# nearest obstacles as input features - map knowledge the paper's raw-state agent must learn -,
# 100 gradient steps after each episode, a 5000-step warm-up) and its own tuned setting, four
# seeds, 400 epochs x 20 episodes (~1M env steps). Reported on the held-out test set.
#   SACHER: SAC + HER with `future` goals and initial temperature 0.1, the study's round 4
#     (docs/learning.md), fixed before the comparison.
# The baselines (SAC, DDPG, DDPG+HER) join with the setting experiments/comparison/tuning.yaml
# picks for them on the fixed tasks.
# Replay: capacity counts rows, and SACHER stores k = 4 relabelled copies of every step, so its
# 1M rows hold the last ~200k env steps while the baselines keep their whole history.
# Run in halves on two cores:
#   sacher run experiments/comparison.yaml --set 'seeds=[0,1]' --out runs/comparison_01
name: comparison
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
  enabled: true
