experiment: point_learning
trial: 15
algorithm: {name: ddpg_her, preset: ddpg_her, agent: {algorithm: ddpg, input_features: raw, hidden: [64, 64], activation: relu, lr_actor: 0.0003, lr_critic: 0.0003, gamma: 0.99, tau: 0.005, batch_size: 128, actor_update_interval: 1, target_update_interval: 1, exploration_noise: 0.1, action_penalty: 0, normalize_observations: false, normalizer_clip: 5, normalizer_eps: 0.01, device: cpu}, replay: {sampler: her, her_strategy: episode, her_k: 4, her_variant: stored, capacity: 1000000, n_step: 1}}
seed: 3
env:
  name: point
  half_width: 1
  step_size: 0.1
  goal_radius: 0.1
  max_steps: 30
  reward: sparse
train:
  epochs: 12
  episodes_per_epoch: 20
  schedule: per_episode
  updates_per_episode: 30
  updates_per_step: 1
  random_steps: 300
  learning_starts: 300
  checkpoint_every: 4
  threads: 1
  tensorboard: true
evaluation:
  episodes: 100
  seed: 20220614
  final_fraction: 0.25
  test_episodes: 1000
  test_seed: 1
