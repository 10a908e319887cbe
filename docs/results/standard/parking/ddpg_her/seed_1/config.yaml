experiment: parking
trial: 5
algorithm: {name: ddpg_her, preset: ddpg_her, agent: {algorithm: ddpg, input_features: raw, hidden: [256, 256], activation: relu, lr_actor: 0.0015, lr_critic: 0.0015, gamma: 0.98, tau: 0.005, batch_size: 512, actor_update_interval: 1, target_update_interval: 1, exploration_noise: 0.1, noise_type: normal, ou_theta: 0.15, ou_dt: 0.01, action_penalty: 0, normalize_observations: false, normalizer_clip: 5, normalizer_eps: 0.01, device: cpu}, replay: {sampler: her, her_strategy: episode, her_k: 4, her_variant: sampled, capacity: 1000000, n_step: 1}}
seed: 1
env:
  name: parking
  max_steps: 100
  reward_weights: [1, 0.3, 0, 0, 0.02, 0.02]
  success_goal_reward: 0.12
train:
  epochs: 40
  episodes_per_epoch: 25
  schedule: per_step
  updates_per_episode: 50
  updates_per_step: 1
  train_freq: 1
  random_steps: 100
  learning_starts: 100
  checkpoint_every: 5
  lr_decay_start: 1
  lr_final_scale: 0
  threads: 1
  tensorboard: false
evaluation:
  episodes: 100
  seed: 20220614
  final_fraction: 0.1
  validation_episodes: 1000
  validation_seed: 1
  test_split_episodes: 5000
  test_split_seed: 20261224
