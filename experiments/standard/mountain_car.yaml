# MountainCarContinuous-v0 (Gymnasium 0.29.1, the `mountain_car` env: 999 steps, +100 at the
# goal, -0.1 a^2 per step), 4 seeds each, at rl-baselines3-zoo's settings (hyperparams/sac.yml,
# td3.yml, ddpg.yml, MountainCarContinuous-v0 entries; SB3 2.x defaults for the rest).
# Zoo (benchmark.md, one agent each): SAC with gSDE 94.7 +/- 1.1 at 50k steps; TD3 93.5 +/- 0.1
# and DDPG 93.5 +/- 0.05 at 300k steps with Ornstein-Uhlenbeck noise.
#
# - SAC (experiments/standard/mountain_car_sac.yaml): gSDE (use_sde, log_std_init -3.67, the noise matrix drawn once per episode:
#   sde_sample_freq -1), [64, 64], lr 3e-4, batch 512, buffer 5e4, a fixed temperature 0.1
#   (ent_coef 0.1), gamma 0.9999, tau 0.01, 32 updates every 32 env steps (train_freq 32,
#   gradient_steps 32), learning_starts 0; 50k env steps (10 epochs x 5 episodes of at most
#   999 steps).
# - TD3 / DDPG: OU noise (noise_std 0.5, theta 0.15, dt 0.01), [400, 300], lr 1e-3, batch 256,
#   buffer 1e6, gamma 0.99, tau 0.005, learning_starts 100, one update per step; 300k env steps
#   (30 epochs x 10 episodes).
name: mountain_car
env:
  name: mountain_car
algorithms:
  - name: td3
    agent: {hidden: [400, 300], lr_actor: 1.0e-3, lr_critic: 1.0e-3, batch_size: 256,
            gamma: 0.99, tau: 0.005, noise_type: ornstein_uhlenbeck, exploration_noise: 0.5,
            ou_theta: 0.15, ou_dt: 0.01}
    replay: {capacity: 1000000}
    train: {random_steps: 100, learning_starts: 100}
  - name: ddpg
    agent: {hidden: [400, 300], lr_actor: 1.0e-3, lr_critic: 1.0e-3, batch_size: 256,
            gamma: 0.99, tau: 0.005, noise_type: ornstein_uhlenbeck, exploration_noise: 0.5,
            ou_theta: 0.15, ou_dt: 0.01}
    replay: {capacity: 1000000}
    train: {random_steps: 100, learning_starts: 100}
seeds: [0, 1, 2, 3]
train:
  epochs: 30
  episodes_per_epoch: 10
  schedule: per_step
  updates_per_step: 1
  checkpoint_every: 5
  tensorboard: false
evaluation:
  episodes: 5
  final_fraction: 0.1
  validation_episodes: 200
report:
  best_algorithm: td3
  paths: 0
