# Fourth calibration of SACHER on bit flipping at n = 40, seed 100 (none of the study's seeds):
# a cool-down. bit_flipping_n40_calibration3.yaml's better variant (TD target clipped to
# [-50, 0], target entropy -1, two gradient steps per env step) rose to 77 % on the curve tasks by
# epoch 50 and then stayed between 67 and 82 % up to epoch 80 (74.9 % on the validation set).
# This run continues that trial from its epoch-80 checkpoint (the run folder copied, its
# config.yaml renamed to this file) for 40 more epochs with every learning rate decayed linearly
# to 0 over epochs 82 to 120 (train.lr_decay_start: 0.667), as the UAV recipe's cool-down does.
# Epochs 1 to 80 are calibration3's, bit for bit.
name: bit_flipping_n40_calibration4
env:
  name: bit_flipping
  n_bits: 40
algorithms:
  - name: sacher
    agent: {gamma: 0.98, initial_alpha: 0.05, target_min: -50, target_max: 0}
    replay: {her_strategy: future, her_k: 4, her_variant: sampled}
variants:
  - {label: clip_entropy_-1_cooldown, set: {agent.target_entropy: -1}}
seeds: [100]
train:
  epochs: 120
  episodes_per_epoch: 50
  schedule: per_step
  updates_per_step: 2
  random_steps: 1000
  learning_starts: 1000
  checkpoint_every: 5
  lr_decay_start: 0.667
  tensorboard: false
evaluation:
  episodes: 100
  final_fraction: 0.1
  validation_episodes: 1000
report:
  best_algorithm: sacher+clip_entropy_-1_cooldown
  paths: 0
