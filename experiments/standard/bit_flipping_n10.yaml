# Bit flipping at n = 10 (bit_flipping.yaml's task: the HER paper's, continuous actions, a
# random goal per episode): SACHER (SAC + HER) against SAC, and DDPG+HER against DDPG, 4 seeds
# each, at most 20k env steps (40 epochs x 50 episodes of at most 10 steps). Published: without
# HER, DQN still solves n = 10 but fails beyond n ~ 13-15; with HER it solves n up to 50 (HER
# paper, Fig. 1).
#
# Settings: the ones every n of the scaling study shares, those that met SACHER's n = 20 target
# (bit_flipping_budget.yaml: two gradient steps per env step) and that n = 40 needed
# (bit_flipping_n40_calibration3.yaml: the HER paper's clip of the TD target to
# [-1 / (1 - gamma), 0] = [-50, 0]), given to all four algorithms alike; the rest as in
# bit_flipping.yaml (SB3's defaults, gamma 0.98, HER future k = 4 sampled at update time, SAC's
# initial temperature 0.05 and target entropy -1, DDPG's learning rates 1e-3). Seeds 0-3; no
# setting was chosen at n = 10.
name: bit_flipping_n10
env:
  name: bit_flipping
  n_bits: 10
algorithms:
  - name: sacher
    agent: {gamma: 0.98, initial_alpha: 0.05, target_min: -50, target_max: 0}
    replay: {her_strategy: future, her_k: 4, her_variant: sampled}
  - name: sac
    agent: {gamma: 0.98, initial_alpha: 0.05, target_min: -50, target_max: 0}
  - name: ddpg_her
    agent: {gamma: 0.98, lr_actor: 1.0e-3, lr_critic: 1.0e-3, target_min: -50, target_max: 0}
    replay: {her_strategy: future, her_k: 4, her_variant: sampled}
  - name: ddpg
    agent: {gamma: 0.98, lr_actor: 1.0e-3, lr_critic: 1.0e-3, target_min: -50, target_max: 0}
seeds: [0, 1, 2, 3]
train:
  epochs: 40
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
