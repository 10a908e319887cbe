# Random obstacle layouts with walls (env.layout: random, env.walls: true): a map drawn per
# episode, 6 to 12 circles of radius 0.5 to 1.5 m at least 1 m apart, leaving the 20 m arena is
# a collision. A screen of the sensed input feature sets, the recipe's settings otherwise
# (comparison/sacher_600_lr_decay.yaml's agent: initial temperature 1, HER future, 100 updates
# after each episode), 2 seeds x 100 epochs x 20 episodes (~300k env steps):
#   sensed_nearest: the 3 nearest obstacles within 5 m (bearing, surface distance, radius)
#   range_sensor: 16 rays round the body, 5 m range, obstacles and walls
# Decided on the fixed curve tasks and the validation set; the test split is not read.
name: layouts_features_screen
env:
  name: uav
  success_mode: arrival
  layout: random
  walls: true
algorithms:
  - name: sacher
    agent: {input_features: sensed_nearest, initial_alpha: 1}
    replay: {her_strategy: future}
variants:
  - {label: sensed_nearest, set: {agent.input_features: sensed_nearest}}
  - {label: range_sensor, set: {agent.input_features: range_sensor}}
seeds: [0, 1]
train:
  epochs: 100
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
  best_algorithm: sacher+sensed_nearest
  paths: 4
tracking:
  enabled: false
