experiment: bit_flipping_n40
trial: 4
algorithm: {name: ddpg_her, preset: ddpg_her, agent: {algorithm: ddpg, input_features: raw, hidden: [256, 256], activation: relu, lr_actor: 0.001, lr_critic: 0.001, gamma: 0.98, tau: 0.005, batch_size: 256, actor_update_interval: 1, target_update_interval: 1, exploration_noise: 0.1, noise_type: normal, ou_theta: 0.15, ou_dt: 0.01, action_penalty: 0, target_min: -50, target_max: 0, normalize_observations: false, normalizer_clip: 5, normalizer_eps: 0.01, device: cpu}, replay: {sampler: her, her_strategy: future, her_k: 4, her_variant: sampled, capacity: 1000000, n_step: 1}}
seed: 0
env:
  name: bit_flipping
  n_bits: 40
  max_steps: 40
  goal: random
train:
  epochs: 120
  steps_per_epoch: 0
  episodes_per_epoch: 50
  schedule: per_step
  updates_per_episode: 50
  updates_per_step: 2
  train_freq: 1
  random_steps: 1000
  learning_starts: 1000
  checkpoint_every: 5
  lr_decay_start: 0.667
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
