# Bit flipping at n = 30 (bit_flipping.yaml's task: the HER paper's, continuous actions, a
# random goal per episode): SACHER (SAC + HER) against SAC, and DDPG+HER against DDPG, 4 seeds
# each, at most 180k env steps (120 epochs x 50 episodes of at most 30 steps). Published: with
# HER the paper solves n up to 50; without HER, DQN fails beyond n ~ 13-15 (HER paper, Fig. 1).
#
# Settings: bit_flipping_n40.yaml's (those every n of the scaling study shares, and n = 40's
# 120 epochs with every learning rate decayed linearly to 0 over epochs 82 to 120, chosen on
# n = 40's calibration seed), so n = 30 gets at least the budget and schedule that the harder
# task needed; nothing was chosen at n = 30. Seeds 0-3; the test split is flown once, after.
# Ran on 2026-12-25 (docs/benchmarks.md, "Bit flipping, n = 30"), as did the no-HER file.
# SAC and DDPG without HER run in bit_flipping_n30_without_her.yaml, for a sixth of the budget
# (the file says why).
name: bit_flipping_n30
env:
  name: bit_flipping
  n_bits: 30
algorithms:
  - name: sacher
    agent: {gamma: 0.98, initial_alpha: 0.05, target_min: -50, target_max: 0}
    replay: {her_strategy: future, her_k: 4, her_variant: sampled}
  - name: ddpg_her
    agent: {gamma: 0.98, lr_actor: 1.0e-3, lr_critic: 1.0e-3, target_min: -50, target_max: 0}
    replay: {her_strategy: future, her_k: 4, her_variant: sampled}
seeds: [0, 1, 2, 3]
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
  best_algorithm: sacher
  paths: 0
