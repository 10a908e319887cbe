# The range sensor's reach (docs/layouts.md, "The screen of the sensed feature sets"): the UAV
# turns slowly (about 5 m of flight to turn 90 degrees), so a 5 m sensor shows an obstacle
# about as late as it can still be avoided, and the screen's range-sensor policies collide on
# 30 % of the validation tasks with curves flat over their last 30 epochs. Here the same trials
# (features_screen.yaml's range_sensor entry: SACHER, 16 rays, seeds 0 and 1, 100 epochs) with
# the rays reaching 10 m (env.sensor_range: 10): what a vehicle needs is the same 360-degree
# range finder, of twice the range. Against features_screen's sacher+range_sensor on the
# validation maps (heldout.csv); the study (study.yaml) takes the range with the higher clean
# success IQM there. The test split is not read.
# Ran on 2026-12-25: 67.9 % clean at 10 m against 69.2 % at 5 m; the study keeps 5 m
# (docs/layouts.md).
name: layouts_sensor_range_screen
env:
  name: uav
  success_mode: arrival
  layout: random
  walls: true
  sensor_range: 10
algorithms:
  - name: sacher
    agent: {input_features: range_sensor, initial_alpha: 1}
    replay: {her_strategy: future}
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
  best_algorithm: sacher
  paths: 4
tracking:
  enabled: false
