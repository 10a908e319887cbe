# Issue 43's study: SACHER, SAC, DDPG and DDPG+HER on random obstacle layouts with walls
# (env.layout: random, env.walls: true: a map per episode, 6 to 12 circles of radius 0.5 to 1.5 m
# at least 1 m apart, leaving the 20 m arena is a collision), each sensing the obstacles with the
# range sensor (16 rays, 5 m, walls included), the set the screen chose on its validation maps
# (features_screen.yaml: 69.2 % clean against 60.5 % for the 3 nearest obstacles). Each
# algorithm keeps its setting from comparison.yaml (its input features replaced), 4 seeds, 500
# epochs x 20 episodes (about 1M env steps per trial: the screen flew about 2k env steps per
# epoch), every learning rate constant for the first two thirds of the epochs and then linear
# towards 0 (sacher_600_lr_decay.yaml's schedule, scaled). Decided on the validation maps; the test
# split's maps (evaluation.test_split_seed) are flown once, by `sacher report --test-split`.
# At about 2.5-3.5 h per trial on one core, run one algorithm's seeds at a time:
#   sacher run experiments/layouts/study.yaml --only sacher --workers 2 --resume
name: layouts_study
env:
  name: uav
  success_mode: arrival
  layout: random
  walls: true
algorithms:
  - name: sacher
    agent: {input_features: range_sensor, initial_alpha: 1}
    replay: {her_strategy: future}
  - name: sac
    agent: {input_features: range_sensor, learn_alpha: false, initial_alpha: 0.003}
  - name: ddpg
    agent: {input_features: range_sensor, exploration_noise: 0.2}
  - name: ddpg_her
    agent: {input_features: range_sensor, exploration_noise: 0.2}
    replay: {her_strategy: future}
seeds: [0, 1, 2, 3]
train:
  epochs: 500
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
  enabled: true
