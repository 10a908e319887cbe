experiment: mountain_car_sac
trial: 0
algorithm: {name: sac, preset: sac, agent: {algorithm: sac, input_features: raw, hidden: [64, 64], activation: relu, lr_actor: 0.0003, lr_critic: 0.0003, lr_alpha: 0.0003, critics: 2, gamma: 0.9999, tau: 0.01, batch_size: 512, target_entropy: -1, initial_alpha: 0.1, learn_alpha: false, log_std_min: -20, log_std_max: 2, cql_weight: 0, cql_actions: 10, use_sde: true, log_std_init: -3.67, sde_sample_freq: 32, actor_update_interval: 1, target_update_interval: 1, action_penalty: 0, normalize_observations: false, normalizer_clip: 5, normalizer_eps: 0.01, device: cpu}, replay: {sampler: uniform, her_strategy: episode, her_k: 4, her_variant: stored, capacity: 50000, n_step: 1}, train: {train_freq: 32, random_steps: 0, learning_starts: 0}}
seed: 0
env:
  name: mountain_car
  goal_velocity: 0
  max_steps: 999
train:
  epochs: 10
  episodes_per_epoch: 5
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
  test_episodes: 200
  test_seed: 1
