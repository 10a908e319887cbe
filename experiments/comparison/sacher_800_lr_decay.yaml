# sacher_800.yaml with its learning rates (actor, critics, temperature) decayed over the last
# 200 epochs: constant through epoch 600, then linear towards 0 (0.5 % of each rate in epoch
# 800; train.lr_decay_start, train.lr_final_scale), a change of Table 1's learning rate. It asks
# whether a cool-down after the 600-epoch trial lifts the clean success on the unforced tasks,
# which 200 more epochs at constant rates do not. Seeds 4 and 5 ran as continuations of their
# 600-epoch trials (sacher run RUN/config.yaml --out RUN --resume --set train.epochs=800
# --set train.lr_decay_start=0.75 --set train.lr_final_scale=0 on a copy of the run folder), so
# the decay is their only difference from sacher_800's seeds 4 and 5:
#   scripts/results.py paired sacher_800 sacher_800_lr_decay
# Seeds 6 and 7 run from scratch (--set 'seeds=[6,7]'); a trial repeats exactly given its seed,
# and the scale is 1 through epoch 600, so a straight run and a continuation give the same rows.
name: sacher_800_lr_decay
env:
  name: uav
  success_mode: arrival
algorithms:
  - name: sacher
    agent: {input_features: goal_obstacles2, initial_alpha: 1}
    replay: {her_strategy: future}
seeds: [4, 5, 6, 7]
train:
  epochs: 800
  episodes_per_epoch: 20
  schedule: per_episode
  updates_per_episode: 100
  random_steps: 5000
  learning_starts: 5000
  checkpoint_every: 5
  lr_decay_start: 0.75
  lr_final_scale: 0.0
evaluation:
  episodes: 100
  final_fraction: 0.1
report:
  best_algorithm: sacher
  paths: 4
tracking:
  enabled: false
