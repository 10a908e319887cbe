# The comparison (docs/results.md): SACHER with the recipe, four seeds, 400 epochs x 20
# episodes (~1M env steps). The same trials as tuned.yaml's SACHER (and the study's round 4).
# Run in two halves: --set 'seeds=[0,1]' --out runs/comparison/sacher_01 and seeds 2, 3.
name: comparison_sacher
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
