# Bit flipping at n = 30 without HER: SAC and DDPG with bit_flipping_n30.yaml's settings,
# 4 seeds, for 20 epochs (30k env steps at most) instead of that file's 120. Without HER the
# only reward other than -1 is an episode that reaches its goal, which random flips do with a
# chance of about 2^-30 a step: if no training episode arrives (train_success 0 in every epoch of
# progress.csv), every reward is -1, the critics can only learn one value for every state and
# action, and the actor gets no direction; the rest of the budget could change that only by
# such a chance arrival. So the no-HER baselines get a sixth of the budget, and their
# progress.csv shows whether any training episode arrived.
name: bit_flipping_n30_without_her
env:
  name: bit_flipping
  n_bits: 30
algorithms:
  - name: sac
    agent: {gamma: 0.98, initial_alpha: 0.05, target_min: -50, target_max: 0}
  - name: ddpg
    agent: {gamma: 0.98, lr_actor: 1.0e-3, lr_critic: 1.0e-3, target_min: -50, target_max: 0}
seeds: [0, 1, 2, 3]
train:
  epochs: 20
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
  best_algorithm: sac
  paths: 0
