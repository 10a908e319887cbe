# Pendulum-v1 (Gymnasium 0.29.1, the `pendulum` env) with SAC, TD3 and DDPG at
# rl-baselines3-zoo's settings (hyperparams/sac.yml, td3.yml, ddpg.yml, Pendulum-v1 entries;
# SB3 2.x defaults for every key the zoo leaves out), 20k env steps, 10 seeds each.
# Zoo (benchmark.md, one agent each, ~750 deterministic episodes): SAC -157.0 +/- 88.7,
# TD3 -151.9 +/- 90.2, DDPG -152.1 +/- 94.3.
#
# How the zoo's keys read here:
# - n_timesteps 20000: 20 epochs x 5 episodes x 200 steps.
# - train_freq 1, gradient_steps 1: schedule per_step, updates_per_step 1.
# - learning_starts n (SB3 acts uniformly at random before it): random_steps = learning_starts = n.
# - SAC: learning_rate 1e-3 for actor, critics and the temperature; SB3 defaults otherwise
#   (net_arch [256, 256], batch 256, buffer 1e6, gamma 0.99, tau 0.005, ent_coef auto from 1.0,
#   target entropy -dim(A), learning_starts 100).
# - TD3 / DDPG: net_arch [400, 300], learning_rate 1e-3, gamma 0.98, buffer 2e5, batch 256
#   (SB3's default), learning_starts 1e4, normal noise std 0.1 in [-1, 1] action units, tau 0.005;
#   TD3: policy delay 2, target noise 0.2 clipped at 0.5; DDPG is SB3's TD3 with one critic,
#   no delay and no target noise (as sacher's ddpg).
# One difference the zoo does not have: sacher stores an episode's transitions when it ends, so
# the updates of the first episode after learning_starts sample the episodes before it.
name: pendulum
env:
  name: pendulum
algorithms:
  - name: sac
    agent: {hidden: [256, 256], lr_actor: 1.0e-3, lr_critic: 1.0e-3, lr_alpha: 1.0e-3,
            batch_size: 256, gamma: 0.99, tau: 0.005}
    replay: {capacity: 1000000}
    train: {random_steps: 100, learning_starts: 100}
  - name: td3
    agent: {hidden: [400, 300], lr_actor: 1.0e-3, lr_critic: 1.0e-3, batch_size: 256,
            gamma: 0.98, tau: 0.005, exploration_noise: 0.1}
    replay: {capacity: 200000}
    train: {random_steps: 10000, learning_starts: 10000}
  - name: ddpg
    agent: {hidden: [400, 300], lr_actor: 1.0e-3, lr_critic: 1.0e-3, batch_size: 256,
            gamma: 0.98, tau: 0.005, exploration_noise: 0.1}
    replay: {capacity: 200000}
    train: {random_steps: 10000, learning_starts: 10000}
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
train:
  epochs: 20
  episodes_per_epoch: 5
  schedule: per_step
  updates_per_step: 1
  checkpoint_every: 5
  tensorboard: false
evaluation:
  episodes: 10
  final_fraction: 0.1
  validation_episodes: 1000
report:
  best_algorithm: sac
  paths: 4
