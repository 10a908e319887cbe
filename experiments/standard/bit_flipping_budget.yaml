# SACHER on bit flipping, n = 20 (bit_flipping.yaml's task and settings), with two gradient
# steps per env step and 60 epochs, so that a trial that learns flies about the whole 40k
# env-step budget (a solved episode ends early: 40 epochs of bit_flipping.yaml flew 25-28k, for
# 85.3 % held-out success against the target 95 %). Chosen on the calibration seed 100
# (bit_flipping_calibration2.yaml, its curve and validation set): at 60 epochs one update per
# env step flew 34.1k env steps to 94.0 % validation success; two updates per step flew 38.5k
# to 99.1 %, 92 % on the curve already at 30.7k (the one-update run: 75 % at 29.1k). The third
# variant (8 relabelled goals per transition) was not run. SB3's target entropy -20 did worse
# than -1 (bit_flipping_calibration.yaml: 58 against 76 % after 40 epochs). Seeds 0-3, the
# study's; the test split is flown once, after.
name: bit_flipping_budget
env:
  name: bit_flipping
  n_bits: 20
algorithms:
  - name: sacher
    agent: {gamma: 0.98, initial_alpha: 0.05}
    replay: {her_strategy: future, her_k: 4, her_variant: sampled}
seeds: [0, 1, 2, 3]
train:
  epochs: 60
  episodes_per_epoch: 50
  schedule: per_step
  updates_per_step: 2
  random_steps: 1000
  learning_starts: 1000
  checkpoint_every: 5
  tensorboard: false
evaluation:
  episodes: 100
  final_fraction: 0.1
  validation_episodes: 1000
report:
  best_algorithm: sacher
  paths: 0
