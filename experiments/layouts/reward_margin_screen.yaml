# The obstacle penalty's reach (docs/layouts.md, "Where the range sensor's policies collide"):
# the reward (eq. 9) costs c1 = 10 per step only where |p - o|^2 - r^2 <= c2, and with the
# paper's c2 = 0.2 that is within 0.07 to 0.19 m of a circle's surface, so the policies learn
# that an obstacle is there only by touching it. Here c2 = 1.5 (the penalty from 0.44 m off a
# 1.5 m circle, 0.82 m off a 0.5 m one): the same trials as features_screen.yaml's
# range_sensor entry (SACHER, 16 rays of 5 m, seeds 0 and 1, 100 epochs) with that reward and
# nothing else changed. A collision is still the circle itself, so clean success means what it
# meant. Against features_screen's sacher+range_sensor on the validation maps (heldout.csv):
# the study (study.yaml) takes the c2 with the higher clean success IQM there. The test split
# is not read.
name: layouts_reward_margin_screen
env:
  name: uav
  success_mode: arrival
  layout: random
  walls: true
  c2: 1.5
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
