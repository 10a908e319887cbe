# The comparison's baselines at the budget and schedule where SACHER meets its targets
# (sacher_600_lr_decay.yaml): each with its setting from comparison.yaml, 600 epochs, every
# learning rate constant through epoch 401 and then linear towards 0 (0.5 % of each rate in
# epoch 600; train.lr_decay_start, train.lr_final_scale). Seeds 4 to 7 are sacher_600_lr_decay's,
# so `sacher compare` and scripts/results.py read the two experiments side by side. Twelve
# trials; run two at a time, one algorithm's seeds at once, e.g. --set 'seeds=[4,5]'.
name: baselines_600_lr_decay
env:
  name: uav
  success_mode: arrival
algorithms:
  - name: sac
    agent: {input_features: goal_obstacles2, learn_alpha: false, initial_alpha: 0.003}
  - name: ddpg
    agent: {input_features: goal_obstacles2, exploration_noise: 0.2}
  - name: ddpg_her
    agent: {input_features: goal_obstacles2, exploration_noise: 0.2}
    replay: {her_strategy: future}
seeds: [4, 5, 6, 7]
train:
  epochs: 600
  episodes_per_epoch: 20
  schedule: per_episode
  updates_per_episode: 100
  random_steps: 5000
  learning_starts: 5000
  checkpoint_every: 5
  lr_decay_start: 0.667
  lr_final_scale: 0.0
evaluation:
  episodes: 100
  final_fraction: 0.1
report:
  paths: 4
tracking:
  enabled: false
