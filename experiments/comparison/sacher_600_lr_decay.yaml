# sacher_600.yaml with its learning rates (actor, critics, temperature) decayed over the last
# 200 epochs: constant through epoch 401, then linear towards 0 (0.5 % of each rate in epoch
# 600; train.lr_decay_start, train.lr_final_scale), a change of Table 1's learning rate. The
# decay has the length and shape of sacher_800_lr_decay.yaml's cool-down but starts from the
# 400-epoch policy, so the pair asks whether the cool-down needs the 200 epochs at full rates
# before it (400k env steps more per trial). Seeds 4 to 7 are sacher_800's: the first 401 rows
# of seeds 4 and 5 equal sacher_600's and sacher_800_lr_decay's for the same seed, so
#   scripts/results.py paired sacher_600 sacher_600_lr_decay
#   scripts/results.py paired sacher_800_lr_decay sacher_600_lr_decay
# compare the policies of the same seeds task by task. Run two at a time: --set 'seeds=[4,5]'.
name: sacher_600_lr_decay
env:
  name: uav
  success_mode: arrival
algorithms:
  - name: sacher
    agent: {input_features: goal_obstacles2, initial_alpha: 1}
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
  best_algorithm: sacher
  paths: 4
tracking:
  enabled: false
