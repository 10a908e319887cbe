# HighwayEnv's parking-v0 with its 2021 semantics (the `parking` env: kinematic bicycle,
# 15 Hz simulation, 5 Hz policy, a random spot with its heading as the goal, reward
# -(|achieved - desired| . [1, 0.3, 0, 0, 0.02, 0.02])^0.5, success above -0.12, 100 policy steps,
# no walls, no parked cars). SACHER (SAC + HER) and DDPG+HER, 4 seeds, at most 100k env steps
# (40 epochs x 25 episodes of at most 100 steps; successful episodes end early, so a trial that
# learns flies fewer).
# Zoo (hyperparams/tqc.yml, parking-v0; benchmark.md, one agent): TQC+HER -6.76 +/- 2.69 mean
# return, episodes ~20 steps, at 100k steps.
# Settings from the zoo's entry: batch 512, gamma 0.98, learning rate 1.5e-3, tau 0.005, HER
# `episode` strategy with k = 4 sampled at update time (SB3's HerReplayBuffer), buffer 1e6,
# learning_starts 100 (SB3's default), one update per env step. One change: the zoo's networks
# are [512, 512, 512]; here [256, 256] (8x fewer multiply-adds per update, to fit this
# 2-core machine's budget).
name: parking
env:
  name: parking
algorithms:
  - name: sacher
    agent: {hidden: [256, 256], batch_size: 512, gamma: 0.98, lr_actor: 1.5e-3,
            lr_critic: 1.5e-3, lr_alpha: 1.5e-3, tau: 0.005}
    replay: {her_strategy: episode, her_k: 4, her_variant: sampled, capacity: 1000000}
  - name: ddpg_her
    agent: {hidden: [256, 256], batch_size: 512, gamma: 0.98, lr_actor: 1.5e-3,
            lr_critic: 1.5e-3, tau: 0.005}
    replay: {her_strategy: episode, her_k: 4, her_variant: sampled, capacity: 1000000}
seeds: [0, 1, 2, 3]
train:
  epochs: 40
  episodes_per_epoch: 25
  schedule: per_step
  updates_per_step: 1
  random_steps: 100
  learning_starts: 100
  checkpoint_every: 5
  tensorboard: false
evaluation:
  episodes: 100
  final_fraction: 0.1
  validation_episodes: 1000
report:
  best_algorithm: sacher
  paths: 4
