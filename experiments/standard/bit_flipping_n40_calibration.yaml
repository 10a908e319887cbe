# Calibration of SACHER on bit flipping at n = 40, seed 100 (none of the study's seeds 0-3), read
# on its curve over the 100 fixed tasks: how many env steps the n = 20 setting
# (bit_flipping_budget.yaml: two gradient steps per env step, initial temperature 0.05, HER future
# k = 4) needs at twice the bits. An episode lasts n = 40 steps, so 100 epochs of 50 episodes are
# at most 200k env steps; a solved episode ends early. The study's budget at n = 40 is stated from
# this curve, then run on seeds 0-3.
# The first attempt kept the n = 20 target entropy -1 and diverged: no arrival in 20 epochs
# (40k env steps); from epoch 13 the entropy estimate fell below the target as the actions
# saturated (the tanh correction of 40 saturated dimensions), the temperature rose from 0.02 to
# 195 and the critic loss to 8e8 (docs/results/standard/bit_flipping_n40_calibrations/target_entropy_-1/).
# This one takes SB3's target entropy -dim(A) = -40, which leaves room for saturated actions.
name: bit_flipping_n40_calibration
env:
  name: bit_flipping
  n_bits: 40
algorithms:
  - name: sacher
    agent: {gamma: 0.98, initial_alpha: 0.05, target_entropy: -40}
    replay: {her_strategy: future, her_k: 4, her_variant: sampled}
seeds: [100]
train:
  epochs: 100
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
