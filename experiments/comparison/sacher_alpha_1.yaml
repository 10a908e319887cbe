# SACHER with initial temperature 1 (SB3's default) instead of the recipe's 0.1, the rest the
# comparison's SACHER entry, four seeds to 400 epochs (~1M env steps): against the comparison's
# SACHER seeds. The leave-one-out ablations put it ahead of the recipe at 150 epochs on the
# fixed tasks' curve (both seeds above both recipe seeds), the figure tuning decisions read;
# whether it replaces 0.1 in the comparison is decided on that curve again, never on the
# held-out test set. SACHER's temperature is its own setting: the baselines' trials stand.
name: sacher_alpha_1
env:
  name: uav
  success_mode: arrival
algorithms:
  - name: sacher
    agent: {input_features: goal_obstacles2, initial_alpha: 1}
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
