# The HER paper's bit-flipping task (Andrychowicz et al. 2017, sec. 3.1) with continuous
# actions (bit i flips where a_i > 0; SB3's BitFlippingEnv(continuous=True)) and a random goal
# per episode as in the paper: n = 20 bits, n steps per episode, reward -1 until every bit
# matches. SACHER (SAC + HER) against SAC, and DDPG+HER against DDPG, 4 seeds each, at most
# 40k env steps (40 epochs x 50 episodes of at most 20 steps; solved episodes end early, so a
# trial that learns flies fewer). Published: with HER and continuous actions,
# n = 20 reaches ~100 % success after ~40k steps (stable-baselines issue 394); without HER,
# DQN fails beyond n ~ 13-15 (HER paper, Fig. 1). Other n: --set env.n_bits=40 (and a budget).
#
# Settings: SB3's SAC / DDPG defaults ([256, 256], batch 256, lr 3e-4 for SAC, 1e-3 for DDPG,
# tau 0.005) except SAC's target entropy, the agent's default -1 where SB3 takes -dim(A) = -20
# (bit_flipping_calibration.yaml: -20 does worse), the HER paper's gamma 0.98, HER future with k = 4 sampled at update time (SB3's
# HerReplayBuffer), one update per env step after 1000 random steps. One choice made here, on
# the fixed tasks' curve of a calibration seed (100, not one of the study's): SAC's initial
# temperature 0.05 instead of SB3's 1.0. From 1.0 the entropy bonus outweighs the -1 rewards:
# SACHER was still at 0 % success after 40k steps, against 79 % after 28k from 0.05.
name: bit_flipping
env:
  name: bit_flipping
  n_bits: 20
algorithms:
  - name: sacher
    agent: {gamma: 0.98, initial_alpha: 0.05}
    replay: {her_strategy: future, her_k: 4, her_variant: sampled}
  - name: sac
    agent: {gamma: 0.98, initial_alpha: 0.05}
  - name: ddpg_her
    agent: {gamma: 0.98, lr_actor: 1.0e-3, lr_critic: 1.0e-3}
    replay: {her_strategy: future, her_k: 4, her_variant: sampled}
  - name: ddpg
    agent: {gamma: 0.98, lr_actor: 1.0e-3, lr_critic: 1.0e-3}
seeds: [0, 1, 2, 3]
train:
  epochs: 40
  episodes_per_epoch: 50
  schedule: per_step
  updates_per_step: 1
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
