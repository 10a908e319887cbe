# MountainCarContinuous-v0, TD3 and DDPG at the zoo's budget in env steps: mountain_car.yaml's
# settings (hyperparams/td3.yml, ddpg.yml: OU noise 0.5, [400, 300], lr 1e-3, batch 256, buffer
# 1e6, gamma 0.99, tau 0.005, learning_starts 100, one update per step) with the budget the
# zoo's n_timesteps gives, 300k env steps (30 epochs x train.steps_per_epoch 10000), where
# mountain_car.yaml's 300 episodes flew 38k to 102k steps on the seeds that arrive (the episodes
# end at the goal). There TD3 reached 88.4-92.5 mean return (2 of 4 seeds >= 90) and DDPG
# 92.0-94.1 on the 3 seeds that arrive; the zoo's agents (93.5) trained to 300k steps.
name: mountain_car_zoo_steps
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
  steps_per_epoch: 10000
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
