experiment: mountain_car_zoo_steps
trial: 7
algorithm: {name: ddpg, preset: ddpg, agent: {algorithm: ddpg, input_features: raw, hidden: [400, 300], activation: relu, lr_actor: 0.001, lr_critic: 0.001, gamma: 0.99, tau: 0.005, batch_size: 256, actor_update_interval: 1, target_update_interval: 1, exploration_noise: 0.5, noise_type: ornstein_uhlenbeck, ou_theta: 0.15, ou_dt: 0.01, action_penalty: 0, target_min: 0, target_max: 0, normalize_observations: false, normalizer_clip: 5, normalizer_eps: 0.01, device: cpu}, replay: {sampler: uniform, her_strategy: episode, her_k: 4, her_variant: stored, capacity: 1000000, n_step: 1}, train: {random_steps: 100, learning_starts: 100}}
seed: 3
env:
  name: mountain_car
  goal_velocity: 0
  max_steps: 999
train:
  epochs: 30
  steps_per_epoch: 10000
  schedule: per_step
  updates_per_episode: 50
  updates_per_step: 1
  train_freq: 1
  random_steps: 1000
  learning_starts: 1000
  checkpoint_every: 5
  lr_decay_start: 1
  lr_final_scale: 0
  threads: 1
  tensorboard: false
evaluation:
  episodes: 5
  seed: 20220614
  final_fraction: 0.1
  validation_episodes: 200
  validation_seed: 1
  test_split_episodes: 5000
  test_split_seed: 20261224
