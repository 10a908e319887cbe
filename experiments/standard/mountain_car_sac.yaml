# MountainCarContinuous-v0 (Gymnasium 0.29.1, the `mountain_car` env: 999 steps, +100 at the
# goal, -0.1 a^2 per step), 4 seeds each, at rl-baselines3-zoo's settings (hyperparams/sac.yml,
# td3.yml, ddpg.yml, MountainCarContinuous-v0 entries; SB3 2.x defaults for the rest).
# Zoo (benchmark.md, one agent each): SAC with gSDE 94.7 +/- 1.1 at 50k steps; TD3 93.5 +/- 0.1
# and DDPG 93.5 +/- 0.05 at 300k steps with Ornstein-Uhlenbeck noise.
#
# - SAC (this file): gSDE (use_sde, log_std_init -3.67; the zoo's sde_sample_freq -1 draws
#   SB3's noise matrix at every rollout, which with train_freq 32 is every 32 env steps, and the
#   updates draw it again: here sde_sample_freq 32. With one matrix per episode (-1 here) no
#   training episode of 4 seeds x 50k steps reached the goal), [64, 64], lr 3e-4, batch 512, buffer 5e4, a fixed temperature 0.1
#   (ent_coef 0.1), gamma 0.9999, tau 0.01, 32 updates every 32 env steps (train_freq 32,
#   gradient_steps 32), learning_starts 0; 50k env steps (10 epochs x 5 episodes of at most
#   999 steps).
# - TD3 / DDPG (experiments/standard/mountain_car.yaml): OU noise (noise_std 0.5, theta 0.15, dt 0.01), [400, 300], lr 1e-3, batch 256,
#   buffer 1e6, gamma 0.99, tau 0.005, learning_starts 100, one update per step; 300k env steps
#   (30 epochs x 10 episodes).
name: mountain_car_sac
env:
  name: mountain_car
algorithms:
  - name: sac
    agent: {hidden: [64, 64], lr_actor: 3.0e-4, lr_critic: 3.0e-4, batch_size: 512,
            gamma: 0.9999, tau: 0.01, learn_alpha: false, initial_alpha: 0.1,
            use_sde: true, log_std_init: -3.67, sde_sample_freq: 32}
    replay: {capacity: 50000}
    train: {train_freq: 32, random_steps: 0, learning_starts: 0}
seeds: [0, 1, 2, 3]
train:
  epochs: 10
  episodes_per_epoch: 5
  schedule: per_step
  updates_per_step: 1
  checkpoint_every: 5
  tensorboard: false
evaluation:
  episodes: 5
  final_fraction: 0.1
  validation_episodes: 200
report:
  best_algorithm: sac
  paths: 0
