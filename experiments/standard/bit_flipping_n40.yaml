# Bit flipping at n = 40 (bit_flipping.yaml's task: the HER paper's, continuous actions, a
# random goal per episode): SACHER (SAC + HER) against SAC, and DDPG+HER against DDPG, 4 seeds
# each, at most 240k env steps (120 epochs x 50 episodes of at most 40 steps). Published: with
# HER the paper solves n up to 50; without HER, DQN fails beyond n ~ 13-15 (HER paper, Fig. 1).
#
# Settings: bit_flipping_n10.yaml's, shared by every n of the scaling study (two gradient steps
# per env step, the TD target clipped to [-50, 0], SB3's defaults otherwise), with n = 40's
# budget and schedule chosen on the calibration seed 100 (none of the study's), read on its
# validation set:
#   - the n = 20 setting without the clip diverged (bit_flipping_n40_calibration.yaml);
#   - with the clip, 80 epochs at constant learning rates: 74.9 % validation success, the
#     curve flat between 67 and 82 % from epoch 50 on (bit_flipping_n40_calibration3.yaml);
#   - the same trial continued to 120 epochs with every learning rate decayed linearly to 0
#     over epochs 82 to 120: 91.8 % validation success after 191k env steps, 97 % on the curve
#     tasks at epoch 120 (bit_flipping_n40_calibration4.yaml).
# This file is that last schedule from scratch. Seeds 0-3; the test split is flown once, after.
# SAC and DDPG without HER run in bit_flipping_n40_without_her.yaml, for a sixth of the budget
# (the file says why).
name: bit_flipping_n40
env:
  name: bit_flipping
  n_bits: 40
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
