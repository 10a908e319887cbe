experiment: tiny
trial: 0
algorithm: {name: sac, preset: sac, agent: {algorithm: sac, input_features: raw, hidden: [16, 16], activation: relu, lr_actor: 0.00029999999999999997, lr_critic: 0.00029999999999999997, lr_alpha: 0.00029999999999999997, gamma: 0.98999999999999999, tau: 0.0050000000000000001, batch_size: 16, target_entropy: -1, initial_alpha: 1, learn_alpha: true, log_std_min: -20, log_std_max: 2, actor_update_interval: 1, target_update_interval: 1, exploration_noise: 0.10000000000000001, policy_noise: 0.20000000000000001, noise_clip: 0.5, policy_delay: 2, normalize_observations: false, normalizer_clip: 5, normalizer_eps: 0.01, device: cpu}, replay: {sampler: uniform, her_strategy: episode, her_k: 4, her_variant: stored, capacity: 1000000, n_step: 1}}
seed: 0
env:
  name: point
  half_width: 1
  step_size: 0.10000000000000001
  goal_radius: 0.10000000000000001
  max_steps: 10
  reward: sparse
train:
  epochs: 2
  episodes_per_epoch: 2
  schedule: per_episode
  updates_per_episode: 2
  updates_per_step: 1
  random_steps: 20
  learning_starts: 20
  checkpoint_every: 1
  threads: 1
  tensorboard: true
evaluation:
  episodes: 3
  seed: 20220614
  final_fraction: 0.10000000000000001
